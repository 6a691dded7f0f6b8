"""Exceptions with messages that name the file, the condition and the field.

Every error smallpert raises on bad input is a :class:`SmallpertError`: a ``ValueError``
(:class:`DataError`, :class:`ModelError`, ...), a ``KeyError`` (:class:`UnknownNameError`) or a
``TypeError`` (:class:`ArgumentTypeError`) as well, so that older ``except`` clauses still work.
"""


class SmallpertError(Exception):
    """Base class of every error raised by smallpert on bad input."""


class DataError(SmallpertError, ValueError):
    """A data file is malformed: the message names the file, the condition and the field."""

    def __init__(self, message, *, file=None, condition=None, field=None):
        where = []
        if file is not None:
            where.append(f"file {file}")
        if condition is not None:
            where.append(f"condition {condition!r}")
        if field is not None:
            where.append(f"field {field!r}")
        self.file, self.condition, self.field = file, condition, field
        self.reason = message
        super().__init__(f"{', '.join(where)}: {message}" if where else message)


class UnitParseError(SmallpertError, ValueError):
    """A value could not be read as a quantity of the expected kind (no file known yet: the
    loaders turn it into a :class:`DataError` naming the file and the field)."""


class ModelError(SmallpertError, ValueError):
    """A model cannot be built for these inputs (e.g. Mach >= 1 in a subsonic correction)."""


class ModeIdentificationError(SmallpertError, ValueError):
    """The eigenstructure does not match any mode pattern the classifier knows."""


class UnknownNameError(SmallpertError, KeyError):
    """A name (a coefficient, a requirement, a mode) that smallpert does not know. Also a
    ``KeyError``, so that ``except KeyError`` written before it keeps working; its message
    is printed as written (a bare ``KeyError`` would print its repr)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class ArgumentTypeError(SmallpertError, TypeError):
    """An argument of the wrong type (e.g. a number where a flight condition is expected);
    the message names the argument."""


class ProjectNotFoundError(SmallpertError, FileNotFoundError):
    """The project folder (the checkout holding ``lib/smallpert/``) cannot be
    found; the message says where smallpert looked and how to point it there
    (``SMALLPERT_PROJECT``)."""
