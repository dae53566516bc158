#!/usr/bin/env python3
"""Time the inspector's edit steps as a teacher sees them: the inspector runs in tmux on
SCENE, a `:set KEY VALUE` is typed for each VALUE, and the time from Enter to the status
line's answer is measured (polling the screen every 5 ms). Compare two binaries by
running this for each, alternating.

    scripts/edit-timing.py BINARY SCENE KEY VALUE...
    scripts/edit-timing.py target/release/raytree \\
        benches/scenes/generated/terrain-1m.toml materials.rock.specular 0.31 0.42 0.53

Needs tmux. The scene file is not written (the edits are left unsaved).
"""
import os
import subprocess
import sys
import time

SESSION = "raytree-edit-timing"


def tmux(*args):
    return subprocess.run(["tmux", *args], capture_output=True, text=True).stdout


def screen():
    return tmux("capture-pane", "-t", SESSION, "-p")


def wait(seen, limit=30.0):
    start = time.time()
    while time.time() - start < limit:
        if seen(screen()):
            return True
        time.sleep(0.005)
    return False


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    binary, scene, key, values = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    binary = os.path.abspath(binary)
    tmux("kill-session", "-t", SESSION)
    command = f"{binary} inspect {scene}; sleep 60"
    tmux("new-session", "-d", "-s", SESSION, "-x", "120", "-y", "40", command)
    try:
        if not wait(lambda s: "primary d1" in s, 60):
            sys.exit("the inspector showed no tree")
        time.sleep(2)
        times = []
        for value in values:
            tmux("send-keys", "-t", SESSION, "-l", f":set {key} {value}")
            time.sleep(0.3)
            start = time.time()
            tmux("send-keys", "-t", SESSION, "Enter")
            # The status line (which may wrap) says the edit once it is shown.
            said = f"set {key} {value} "
            if wait(lambda s: said in " ".join(s.splitlines()[-4:])):
                times.append(f"{time.time() - start:.3f}")
            else:
                times.append("none")
            time.sleep(1.0)
        print(" ".join(times))
    finally:
        tmux("kill-session", "-t", SESSION)


if __name__ == "__main__":
    main()
