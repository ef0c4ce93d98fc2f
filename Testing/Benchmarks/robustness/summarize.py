"""Table of a robustness sweep (run_sweep.sh): one line per run CASE.PLACEMENT from the files the
run left in OUTDIR, any of which may be missing (a run that timed out or was refused has no
.json, .vtu or .check):
  CASE.PLACEMENT.rc      "EXIT_CODE SECONDS"
  CASE.PLACEMENT.expect  mesh | refuse   (make_inputs.py --list; "mesh" when absent)
  CASE.PLACEMENT.json    `metricalign adapt --json` (figures from its "adapt" summary)
  CASE.PLACEMENT.log     the CLI's output; its "metricalign adapt: ..." line is the refusal
  CASE.PLACEMENT.check   the line of ../geometries/check_output.py: VALID or INVALID: reasons
A line starts with "!" when the run did not do what its case expects: a mesh case that failed,
timed out, gave no output or an INVALID mesh; a refuse case that gave a mesh, crashed or exited
1 without a message.

Usage: python3 summarize.py OUTDIR [CASE.PLACEMENT ...] [--no-header]
       python3 summarize.py --header            (the header line only)
  All runs in OUTDIR, sorted, and a count of the flagged ones when no run is named.
  Plain python3 is enough (json only).
"""
import glob
import json
import os
import sys

HEADER = "%1s %-22s %-10s %3s %7s %7s %9s %6s %6s %6s %-13s %-10s %-52s %s" % (
    "!", "case", "placement", "rc", "seconds", "tets", "predicted", "band", "Qmin", "Qmean",
    "length", "used", "first target not met", "result")
TNM_WIDTH = 52


def text(name):
    try:
        with open(name) as f:
            return f.read()
    except OSError:
        return None


def figures(name):
    """The 'adapt' summary of a --json file (top-level keys as a fallback), or None."""
    try:
        with open(name) as f:
            d = json.load(f)
    except (OSError, ValueError):
        return None
    a = dict(d)
    a.update(d.get("adapt", {}))
    return a


def number(value, fmt):
    return fmt % value if isinstance(value, (int, float)) else "-"


def quality(value):
    if not isinstance(value, (int, float)):
        return "-"
    return "%.3f" % value if value == 0 or value >= 0.001 else "%.0e" % value


def message(log):
    """The CLI's own error line ("metricalign adapt: ..."), without the prefix, or ''."""
    lines = [line.strip() for line in (log or "").splitlines()]
    errors = [line for line in lines if line.startswith("metricalign adapt:")]
    return errors[-1][len("metricalign adapt:"):].strip() if errors else ""


def row(base):
    """(flagged, line) of one run; base = OUTDIR/CASE.PLACEMENT."""
    case, placement = os.path.basename(base).rsplit(".", 1)
    rc_text = (text(base + ".rc") or "").split()
    rc = int(rc_text[0]) if rc_text else None
    seconds = float(rc_text[1]) if len(rc_text) > 1 else None
    expect = (text(base + ".expect") or "mesh").strip()
    a = figures(base + ".json") or {}
    check = (text(base + ".check") or "").strip().splitlines()
    check = check[0] if check else ""
    error = message(text(base + ".log"))

    tnm = a.get("targets_not_met")
    first = ""
    if isinstance(tnm, list) and tnm:
        first = str(tnm[0])
        more = " (+%d)" % (len(tnm) - 1) if len(tnm) > 1 else ""
        if len(first) + len(more) > TNM_WIDTH:
            first = first[:TNM_WIDTH - len(more) - 3] + "..."
        first += more
    elif isinstance(tnm, list):
        first = "none"

    flagged = True
    if rc is None:
        result = "not run (no .rc)"
    elif expect == "refuse":
        if rc == 1 and error:
            flagged, result = False, "refused as expected: " + error
        elif rc == 1:
            result = "exit 1 without a message (expected a refusal)"
        elif rc == 0:
            result = "not refused (expected a refusal): " + (check or "no check")
        else:
            result = "exit %d (expected a refusal with exit 1)%s" % (
                rc, ": " + error if error else "")
    elif rc == 124:
        result = "timeout after %s s" % number(seconds, "%.0f")
    elif rc != 0:
        result = "exit %d%s" % (rc, ": " + error if error else "")
    elif check.startswith("VALID"):
        flagged, result = False, "VALID"
    else:
        result = check or "no validity check"

    length = "-"
    if isinstance(a.get("edge_length_min"), (int, float)):
        length = "%.3g-%.3g" % (a["edge_length_min"], a.get("edge_length_max", float("nan")))
    band = a.get("edges_in_band")
    line = "%1s %-22s %-10s %3s %7s %7s %9s %6s %6s %6s %-13s %-10s %-52s %s" % (
        "!" if flagged else "", case, placement, "-" if rc is None else rc,
        number(seconds, "%.1f"), number(a.get("tets"), "%d"),
        number(a.get("predicted_tets"), "%.0f"),
        number(100 * band, "%.1f%%") if isinstance(band, (int, float)) else "-",
        quality(a.get("quality_min")), quality(a.get("quality_mean")), length,
        a.get("placement_used", "-"), first or "-", result)
    return flagged, line


def main():
    if sys.argv[1:] == ["--header"]:
        print(HEADER)
        return
    args = [a for a in sys.argv[1:] if a != "--no-header"]
    header = "--no-header" not in sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    out, runs = args[0], args[1:]
    named = bool(runs)
    if not named:
        names = {os.path.basename(f).rsplit(".", 1)[0] for ext in ("rc", "json", "log")
                 for f in glob.glob(os.path.join(out, "*.*." + ext))}
        runs = sorted(names)
    if header:
        print(HEADER)
    flagged = 0
    for run in runs:
        bad, line = row(os.path.join(out, run))
        flagged += bad
        print(line)
    if not named:
        print("%d run(s), %d flagged (lines starting with !)" % (len(runs), flagged))


main()
