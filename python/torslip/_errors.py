"""The errors torslip raises: the same as the program's, with where they come from."""


class InputError(ValueError):
    """Bad input: a scene the reader refuses, with its place in the scene text.

    ``str(error)`` reads ``file:line:column: key 'k': what is wrong``, as the program prints it;
    ``file``, ``line``, ``column`` (1-based, 0 where unknown) and ``key`` (the dotted key, e.g.
    ``contact.hertz.P``) say the same piece by piece.
    """

    def __init__(self, message, file="", line=0, column=0, key=""):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.key = key


class SolverError(RuntimeError):
    """The solver could not meet its tolerance (or the scene's numbers overflow at set-up)."""
