"""Errors a user can fix.  Every message says what was wrong and what is allowed."""


class InputError(ValueError):
    """A parameter outside what the model allows (a negative stiffness, a bad option…)."""
