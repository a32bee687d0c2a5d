"""What a scene's checks raise and warn."""


class SceneError(ValueError):
    """A scene that cannot be run; the message names the key, the value and what is valid."""


class SceneWarning(UserWarning):
    """A scene that runs but asks for something outside a theory's range (the wave is
    beyond the breaking limit, or Madsen's second-order term outside its validity)."""
