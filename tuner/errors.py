"""The one exception type that the command line turns into a one-line message."""


class InputError(ValueError):
    """Bad user input: a malformed file, an out-of-range value, a missing study.

    The message names the field and the fix; `tuner` prints it on one line and
    exits with status 2.
    """
