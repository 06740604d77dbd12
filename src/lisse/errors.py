"""The ways a run can stop early, each with its own exit code and a message for the user, and the
error of a case that cannot be run."""


class CaseError(ValueError):
    """A case that cannot be run: the message names the field, the value and what is allowed."""


class RunStopped(Exception):
    """A run that stopped before t_end; `exit_code` is what the command line returns."""

    exit_code = 1


class Interrupted(RunStopped):
    """SIGINT or SIGTERM: the run finished its step, saved a checkpoint and its outputs."""

    def __init__(self, message: str, signum: int):
        super().__init__(message)
        self.exit_code = 128 + signum


class BlowUp(RunStopped):
    """The scheme failed (NaN, density out of range, collapsing time step); the last good state
    was saved."""

    exit_code = 3


class OutputError(RunStopped):
    """An output could not be written (a full disk, a read-only folder)."""

    exit_code = 4
