"""`metricalign adapt --progress` prints the mesher's stages with their progress and elapsed
time on stderr, in order, ending at 100%, and leaves stdout to the JSON summary; without
`--progress` stderr carries no progress lines. A flag followed by another option takes no value
(`--keep-boundary -o OUT` once read -o as the flag's value and OUT as a second input)."""
import json
import os
import re
import subprocess
import tempfile

import metricalign_testing as T

CLI = os.environ.get("METRICALIGN_CLI")
T.check(CLI and os.path.exists(CLI), "METRICALIGN_CLI is not set to the built CLI")
work = tempfile.mkdtemp(prefix="metricalign_progress_")
box = os.path.join(work, "box.vtu")
start = os.path.join(work, "start.vtu")
subprocess.run([CLI, "box", "4", "-o", box], check=True, stdout=subprocess.DEVNULL)
subprocess.run([CLI, "analytic", box, "--kind", "uniform", "--h", "0.15", "-o", start], check=True,
               stdout=subprocess.DEVNULL)

LINE = re.compile(r"^metricalign adapt: \[ *([0-9.]+) s\] +([0-9]+)% (\S.*)$")


def adapt(*extra):
    out = os.path.join(work, "out.vtu")
    result = subprocess.run([CLI, "adapt", start, "-o", out, "--placement", "standard"] +
                            list(extra), capture_output=True, text=True)
    T.check(result.returncode == 0, "adapt failed: " + result.stderr)
    json.loads(result.stdout)  # stdout stays the summary alone
    return [LINE.match(line) for line in result.stderr.splitlines() if LINE.match(line)]


lines = adapt("--progress")
stages = [m.group(3) for m in lines]
percents = [int(m.group(2)) for m in lines]
seconds = [float(m.group(1)) for m in lines]
T.check(len(lines) >= 5, "too few progress lines: %r" % stages)
for stage in ("surface", "placement", "optimisation", "output"):
    T.check(stage in stages, "stage %r missing from %r" % (stage, stages))
T.check(stages.index("surface") < stages.index("placement") < stages.index("optimisation"),
        "stages out of order: %r" % stages)
T.check(percents == sorted(percents), "progress goes backwards: %r" % percents)
T.check(seconds == sorted(seconds), "elapsed time goes backwards: %r" % seconds)
T.check(percents[-1] == 100, "progress does not end at 100%%: %r" % percents)
T.check(not adapt(), "progress lines printed without --progress")
flagged = os.path.join(work, "flagged.vtu")
result = subprocess.run([CLI, "adapt", start, "--metric", "Metric", "--keep-boundary", "-o", flagged,
                         "--placement", "standard", "--max-iterations", "1"],
                        capture_output=True, text=True)
T.check(result.returncode == 0 and os.path.exists(flagged),
        "a flag before -o: " + result.stderr)
print("progress lines:", len(lines), stages)
