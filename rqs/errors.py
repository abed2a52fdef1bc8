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


class ParameterError(InputError):
    """A parameter's value is out of range.

    The message names the parameters as the Python API spells them (``nsamples
    must be at least 2``); `parameters` lists those names, so the shell can
    print its option names (``-nsamples``) in their place.
    """

    def __init__(self, message, *parameters):
        self.parameters = parameters
        super().__init__(message)

    def __reduce__(self):
        return type(self), (str(self), *self.parameters)


class CoverageError(InputError):
    """A reference does not cover the surface (or the points) it is asked about."""


class FileFormatError(InputError):
    """A file's contents are malformed or disagree with its header.

    `what` (e.g. "VDF file") lets the shell word it as before: `VDF file "PATH" PROBLEM`.
    """

    def __init__(self, path, problem, what=None):
        self.path = str(path)
        self.problem = problem
        self.what = what
        super().__init__(f'{self.path}: {problem}')

    def __reduce__(self):  # pickles across worker processes
        return type(self), (self.path, self.problem, self.what)


class FileAccessError(RQSError, OSError):
    """A file cannot be opened, read or written (the system's reason in the message)."""

    def __init__(self, path, problem, action=None):
        self.path = str(path)
        self.problem = problem
        self.action = action  # e.g. "read VDF file": the shell says `couldn't read VDF file "PATH": ...`
        super().__init__(f'{self.path}: {problem}')

    def __str__(self):
        return f'{self.path}: {self.problem}'

    def __reduce__(self):
        return type(self), (self.path, self.problem, self.action)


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
