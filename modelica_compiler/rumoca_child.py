"""The front end's child process: rumoca's flat and DAE forms of one class, pickled to the parent.

``frontend`` runs this file as a script in a fresh interpreter (``python rumoca_child.py``, which
imports rumoca and nothing of this package). A fresh interpreter rather than a fork: rumoca 0.10.2
segfaults on some models, which must not take the build down, and once a process has used rumoca its
native thread pool exists only there, so a forked child of it waits for that pool forever. A script
rather than ``multiprocessing``'s spawn or fork server: those re-run the caller's ``__main__``, which
a user's script without an ``if __name__ == "__main__"`` guard cannot survive.

stdin: the pickled ``(roots, file, class_name)``; stdout: the pickled ``(outcome, first, second)``
with outcome "ok" (flat, dae), "error" (rumoca's message) or "exception" (another failure's text).
Whatever rumoca itself prints goes to stderr.
"""

import os
import pickle
import sys

import rumoca


def main() -> None:
    result_pipe = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)                    # rumoca's own printing must not mix with the pickled result
    roots, file, class_name = pickle.load(sys.stdin.buffer)
    try:
        model = rumoca.Session(roots=roots).load(file, model=class_name)
        result = ("ok", model.to_dict("flat"), model.to_dict("dae"))
    except rumoca.RumocaError as error:
        result = ("error", str(error), None)
    except Exception as error:  # noqa: BLE001 (handed to the parent, whose own_fault reports it)
        result = ("exception", f"{type(error).__name__}: {error}", None)
    pickle.dump(result, result_pipe, protocol=pickle.HIGHEST_PROTOCOL)
    result_pipe.close()


if __name__ == "__main__":
    main()
