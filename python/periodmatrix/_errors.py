"""periodmatrix.Error: the one exception of the package (the C++ library's pm::Error)."""


class Error(ValueError):
    """A problem with the input or the computation.

    ``code`` is the library's code name ("non_manifold_edge", "io", ...; README "Exit statuses"),
    ``exit_status`` the status the CLI exits with for it, ``element`` the offending element in the
    input's own 0-based numbering ("edge (3, 17)", "face 12", "line 40"), or "" when there is none.
    The Python layer adds the code "several_components" (exit status 2, a usage error) for
    ``period_matrix`` on a mesh with more than one connected component.
    """

    def __init__(self, message, code="internal", exit_status=1, element=""):
        super().__init__(message)
        self.code = code
        self.exit_status = int(exit_status)
        self.element = element

    def __reduce__(self):  # picklable with its attributes (Dask ships exceptions between processes)
        return (type(self), (str(self), self.code, self.exit_status, self.element))


class InputTypeError(Error, TypeError):
    """A mesh argument of the wrong type, dtype or shape: both a TypeError and a periodmatrix.Error
    (code "usage", exit status 2)."""

    def __init__(self, message, code="usage", exit_status=2, element=""):
        super().__init__(message, code, exit_status, element)


def make_error(code, exit_status, message, element="", cls=Error):
    """An error whose text reads like the CLI's: "code: message [element]"."""
    text = f"{code}: {message}" + (f" [{element}]" if element else "")
    return cls(text, code, exit_status, element)


def usage_error(message, element=""):
    return make_error("usage", 2, message, element)


def type_error(message, element=""):
    return make_error("usage", 2, message, element, InputTypeError)
