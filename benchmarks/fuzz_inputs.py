"""Long fuzz of vehdyn's inputs: mutated shipped files, --set items and CLI options.

    PYTHONPATH=src python benchmarks/fuzz_inputs.py --cases 3000 --seed 1 --workers 1
    python benchmarks/fuzz_inputs.py --replay /tmp/vehdyn-fuzz/failures.json --id 1:17

Prints a table of outcome classes (see tests/fuzz/oracle.py) and the distinct failures, and
writes every failing case (input, command, output) to a JSON file under /tmp for reproduction
(--replay writes one case's files into a folder and prints the command to run there).
Case i of a seed is always the same case, so a range can be rerun: --start 1200 --cases 1.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from fuzz.commands import generate  # noqa: E402
from fuzz.mutations import Case  # noqa: E402
from fuzz.oracle import OK, Pool, argv_in, classify, execute, materialize  # noqa: E402


def signature(case: Case, outcome: str, why: str, raw: dict) -> str:
    """What makes two failures the same bug: the raising place, or the message's pattern."""
    if outcome == "TRACEBACK":
        kind = (raw.get("exception") or why).split(":")[0]
        return f"TRACEBACK {kind} at {raw.get('location') or '?'}"
    if outcome == "SUSPICIOUS-ACCEPT":
        return f"SUSPICIOUS-ACCEPT {case.mutation.split(' ')[0]} [{_target(case)}]"
    if outcome == "HANG":
        return f"HANG {case.argv[:1]} {case.mutation}"
    pattern = re.sub(r"'[^']*'|\"[^\"]*\"", "'…'", why)
    pattern = re.sub(r"/tmp/\S+|\d+(\.\d+)?", "#", pattern)
    return f"{outcome} {pattern[:90]}"


def _target(case: Case) -> str:
    if case.family == "file":
        return case.detail.split(":")[0]
    if case.family == "set":
        return "--set " + case.argv[0]
    return case.argv[0] if case.argv else "-"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--workers", type=int, default=1, help="at most 2 (shared machine)")
    ap.add_argument("--subprocess-share", type=float, default=0.03,
                    help="share of cases run as `python -m vehdyn` (the rest: CliRunner)")
    ap.add_argument("--minutes", type=float, default=None, help="stop after this wall time")
    ap.add_argument("--out", type=Path, default=Path("/tmp/vehdyn-fuzz/failures.json"))
    ap.add_argument("--replay", type=Path, help="a failures JSON file: rerun one case")
    ap.add_argument("--id", help="with --replay: the case id, e.g. 1:17")
    ap.add_argument("--summarize", type=Path,
                    help="a failures JSON file: judge its cases again, list distinct failures")
    args = ap.parse_args()
    if args.replay:
        return replay(args.replay, args.id)
    if args.summarize:
        return summarize(args.summarize)
    return fuzz(args)


def fuzz(args) -> int:
    cases = generate(args.seed, args.cases, args.start, args.subprocess_share)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    counts, by_family = Counter(), defaultdict(Counter)
    groups: dict[str, list] = defaultdict(list)
    failures, t0 = [], time.monotonic()
    deadline = t0 + 60 * args.minutes if args.minutes else None

    def record(case: Case, raw: dict) -> None:
        outcome, why = classify(case, raw)
        counts[outcome] += 1
        by_family[case.family][outcome] += 1
        if outcome not in OK:
            sig = signature(case, outcome, why, raw)
            groups[sig].append(case.id)
            failures.append({"id": case.id, "outcome": outcome, "why": why, "signature": sig,
                             "case": case.to_json(), "raw": raw})
        done = sum(counts.values())
        if done % 100 == 0:
            rate = done / (time.monotonic() - t0)
            print(f"{done}/{len(cases)} cases, {rate:.1f}/s, {len(failures)} failing",
                  file=sys.stderr, flush=True)
            _save(args.out, failures)
        if deadline and time.monotonic() > deadline:
            raise TimeoutError

    pool = Pool(min(args.workers, 2))
    try:
        pool.run(cases, record)
    except (TimeoutError, KeyboardInterrupt):
        print("stopped early", file=sys.stderr)
    finally:
        pool.close()
    _save(args.out, failures)
    wall = time.monotonic() - t0
    print_table(counts, by_family, groups, failures, wall)
    print(f"failing cases: {args.out}")
    return 0


def _save(path: Path, failures: list) -> None:
    tmp = path.with_suffix(".part")
    tmp.write_text(json.dumps(failures, indent=1))
    tmp.replace(path)


def print_table(counts, by_family, groups, failures, wall: float) -> None:
    total = sum(counts.values())
    families = sorted(by_family)
    print(f"\n{total} cases in {wall / 60:.1f} min ({total / wall:.1f} cases/s)\n")
    print(f"{'outcome':<20}{'all':>7}" + "".join(f"{f:>8}" for f in families))
    for outcome, n in counts.most_common():
        mark = "" if outcome in OK else "  <-"
        print(f"{outcome:<20}{n:>7}" + "".join(f"{by_family[f][outcome]:>8}" for f in families)
              + mark)
    print(f"\n{len(groups)} distinct failures (signature: cases, first case, its input):")
    detail = {f["id"]: f for f in failures}
    for sig, ids in sorted(groups.items(), key=lambda kv: -len(kv[1])):
        smallest = min(ids, key=lambda i: len(detail[i]["case"]["detail"]))
        c = detail[smallest]["case"]
        print(f"- {sig}: {len(ids)}, e.g. {smallest}: {c['detail'][:160]!r}\n"
              f"    vehdyn {' '.join(a[:80] for a in c['argv'])}")


def summarize(path: Path) -> int:
    """The distinct failures of a saved run, judged by the current oracle (harness fixes
    apply; cases that passed then are not in the file)."""
    groups, failures, counts = defaultdict(list), [], Counter()
    for f in json.loads(path.read_text()):
        case = Case.from_json(f["case"])
        if f["raw"].get("harness"):
            counts["HARNESS-ERROR"] += 1
            continue
        outcome, why = classify(case, f["raw"])
        counts[outcome] += 1
        if outcome not in OK:
            sig = signature(case, outcome, why, f["raw"])
            groups[sig].append(case.id)
            failures.append({**f, "outcome": outcome, "why": why, "signature": sig})
    by_family = defaultdict(Counter)
    for f in failures:
        by_family[f["case"]["family"]][f["outcome"]] += 1
    print_table(counts, by_family, groups, failures, 1.0)
    return 0


def replay(path: Path, case_id: str | None) -> int:
    failures = json.loads(path.read_text())
    chosen = [f for f in failures if case_id in (None, f["id"])][:1]
    if not chosen:
        print(f"no case {case_id} in {path}", file=sys.stderr)
        return 2
    case = Case.from_json(chosen[0]["case"])
    folder = Path(f"/tmp/vehdyn-fuzz/replay-{case.id.replace(':', '-')}")
    materialize(case, folder)
    print(f"files in {folder}\ncd {folder} && vehdyn {' '.join(argv_in(case, folder))}")
    case.subprocess = case.argv[:1] != ["@load_case"]
    raw = execute(case, folder)
    print(json.dumps({k: raw[k] for k in ("exit_code", "stdout", "stderr")}, indent=1)[:4000])
    print("outcome:", *classify(case, raw))
    return 0


if __name__ == "__main__":
    sys.exit(main())
