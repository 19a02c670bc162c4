from typing import Literal

WorkerStateState = Literal[
    "busy", "failed", "ready", "restarting", "starting", "stopped"
]

WORKER_STATE_STATE_VALUES: set[WorkerStateState] = {
    "busy",
    "failed",
    "ready",
    "restarting",
    "starting",
    "stopped",
}


def check_worker_state_state(value: str) -> WorkerStateState:
    if value in WORKER_STATE_STATE_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {WORKER_STATE_STATE_VALUES!r}"
    )
