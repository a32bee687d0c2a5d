"""tables/numerics_comparison (sphtank.reproduction.numerics_comparison): each number of a
profile's tables beside its paper-numerics twin's and the paper's, row by row."""
import math

import pandas as pd

from sphtank.reproduction import numerics_comparison


def _table4(folder, ht1):
    folder.mkdir(parents=True)
    frame = pd.DataFrame({"d1_cm": [0, 10], "case": ["a", "b"], "paper_Ht1_cm": [4.0, 1.0],
                          "sph_Ht1_cm": ht1, "paper_Hr_cm": [5.0, 6.0], "sph_Hr_cm": [4.5, 5.5]})
    (folder / "table4_floating_immersion.csv").write_text("# study immersion, dx = 0.02 m\n" + frame.to_csv(index=False))


def test_each_row_carries_ours_the_twins_and_the_papers_value(tmp_path):
    _table4(tmp_path / "quick" / "tables", [3.9, 1.2])
    _table4(tmp_path / "twin" / "tables", [3.1, 0.8])
    table = numerics_comparison.write(tmp_path / "quick" / "tables", tmp_path / "twin" / "tables", "quick", "twin",
                                      "default", tmp_path / "c.csv", tmp_path / "c.md")
    row = table[(table.quantity == "Ht1_cm") & (table.row == "10")].iloc[0]
    assert (row.ours, row.ours_paper_numerics, row.reference_value, row.reference) == (1.2, 0.8, 1.0, "paper")
    assert len(table) == 4   # two quantities of two rows; the tables absent from both are left out
    assert "study immersion, dx = 0.02 m" in (tmp_path / "c.csv").read_text()


def test_a_twin_not_run_leaves_its_column_empty_and_says_so(tmp_path):
    _table4(tmp_path / "quick" / "tables", [3.9, 1.2])
    table = numerics_comparison.write(tmp_path / "quick" / "tables", tmp_path / "none", "quick", "twin",
                                      "default", tmp_path / "c.csv", tmp_path / "c.md")
    assert table.ours.notna().all() and table.ours_paper_numerics.isna().all()
    assert "No tables of profile twin here" in (tmp_path / "c.md").read_text()
    assert not math.isnan(table.reference_value.iloc[0])


def test_report_md_shows_the_comparison_where_the_profile_has_one(tmp_path):
    from sphtank.reproduction import report

    _table4(tmp_path / "quick" / "tables", [3.9, 1.2])
    _table4(tmp_path / "twin" / "tables", [3.1, 0.8])
    numerics_comparison.write(tmp_path / "quick" / "tables", tmp_path / "twin" / "tables", "quick", "twin", "default",
                              tmp_path / "quick" / "tables" / "numerics_comparison.csv",
                              tmp_path / "quick" / "tables" / "numerics_comparison.md")
    text = report.build_report(tmp_path / "quick", "quick")
    section = text[text.index("## Ours with the default numerics"):]
    body = section.split("##")[1]
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in body.splitlines() if line.startswith("| table4")]
    assert ["table4_floating_immersion", "10", "Ht1_cm", "paper", "1", "1.2", "0.8"] in cells
    (tmp_path / "quick" / "tables" / "numerics_comparison.csv").unlink()
    assert "## Ours with the default numerics" not in report.build_report(tmp_path / "quick", "quick")
