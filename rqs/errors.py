"""The library's exceptions.

The Tcl-free library (objects, algorithms, metrics, studies) raises only these, or
plain Python errors of the same roots, so a notebook user can catch `ValueError` or
`OSError` as usual. The command layer (`rqs.modules`) turns them into Tcl errors
that name the handles involved; their messages are written for a person to act on.
"""


class RQSError(Exception):
    """Base of every error rqs's library raises on purpose."""


class InputError(RQSError, ValueError):
    """An argument's value cannot be used: a bad band, size, dtype, axis order, ..."""


class CoverageError(InputError):
    """A reference does not cover the surface (or the points) it is asked about."""


class FileFormatError(InputError):
    """A file's contents are malformed or disagree with its header."""

    def __init__(self, path, problem):
        self.path = str(path)
        self.problem = problem
        super().__init__(f'{self.path}: {problem}')

    def __reduce__(self):  # pickles across worker processes
        return type(self), (self.path, self.problem)


class FileAccessError(RQSError, OSError):
    """A file cannot be opened, read or written (the system's reason in the message)."""

    def __init__(self, path, problem):
        self.path = str(path)
        self.problem = problem
        super().__init__(f'{self.path}: {problem}')

    def __str__(self):
        return f'{self.path}: {self.problem}'

    def __reduce__(self):
        return type(self), (self.path, self.problem)


class MissingExtraError(RQSError, ImportError):
    """An optional dependency is not installed; the message says what to install."""

    def __init__(self, package, extra, what):
        self.package = package
        self.extra = extra
        self.what = what
        super().__init__(f'{what} needs the Python package "{package}": '
                         f'install it with  pip install "rqs-shell[{extra}]"  (or pip install {package})')

    def __reduce__(self):
        return type(self), (self.package, self.extra, self.what)
