"""Root of the project's exception tree; each subpackage derives its own errors from it."""


class SkillTransferError(Exception):
    """An error the user can act on; the CLI prints it as one line and exits with code 2."""
