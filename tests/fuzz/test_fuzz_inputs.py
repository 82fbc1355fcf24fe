"""The derandomised input fuzz: a fixed sample of mutated files, --set items and options
(tests/fuzz/sample.py), each judged by the fuzz oracle: no traceback, no hang, no accepted
unknown key or misread number, and errors in one line naming the file, key or option.

Cases of a known failure class are strict xfail: when the fix lands the case passes, the test
reports XPASS as a failure, and its marker in sample.py is to be removed. Such a case fails as
expected only with the outcome its class shows today (sample.BUG_OUTCOME): another outcome (a
new failure, or the harness breaking) is a plain failure. The long search is
benchmarks/fuzz_inputs.py.
"""

from __future__ import annotations

import pytest

from .mutations import Case
from .oracle import OK, Pool, classify
from .sample import BUG_OUTCOME, BUGS, SAMPLE


class KnownFailure(AssertionError):
    """A case failed with the outcome of its known bug class."""


@pytest.fixture(scope="module")
def pool():
    workers = Pool(1)
    yield workers
    workers.close()


def _param(case: Case, bug: str | None):
    marks = [pytest.mark.xfail(strict=True, raises=KnownFailure, reason=BUGS[bug])] if bug \
        else []
    return pytest.param(case, bug, id=case.id[:70], marks=marks)


@pytest.mark.parametrize("case, bug", [_param(c, b) for c, b in SAMPLE])
def test_fuzz_case(pool, case, bug):
    outcome, why = classify(case, pool.run_one(case))
    if bug and outcome == BUG_OUTCOME[bug]:
        raise KnownFailure(f"{outcome}: {why}")
    assert outcome in OK, f"{outcome}: {why}"


def test_sample_covers_every_mutation_family():
    families = {c.family for c, _ in SAMPLE}
    assert families == {"file", "set", "option"}
    assert all(bug in BUGS for _, bug in SAMPLE if bug)
    assert set(BUG_OUTCOME) == set(BUGS)
    assert set(BUG_OUTCOME.values()) <= {"TRACEBACK", "HANG", "HUGE-ERROR", "MULTI-LINE",
                                         "VAGUE-ERROR", "BAD-JSON", "SUSPICIOUS-ACCEPT"}
    assert len({c.id for c, _ in SAMPLE}) == len(SAMPLE)  # pytest ids stay distinct


# -- the oracle itself: each failure class is recognised ----------------------------------
def _case(**kw) -> Case:
    return Case(**{"id": "x", "family": "file", "mutation": "m", "argv": ["info", "f.toml"],
                   "names": ["f.toml"], **kw})


def _raw(code, stderr="", stdout="", **kw):
    return {"exit_code": code, "stdout": stdout, "stderr": stderr, "exception": None, **kw}


@pytest.mark.parametrize("case, raw, outcome", [
    (_case(), _raw(2, "error: f.toml: chassis.mass: expected a number\n"),
     "OK-one-line-error"),
    (_case(), _raw(None, timed_out=True), "HANG"),
    (_case(), _raw(1, exception="OverflowError: int too large"), "TRACEBACK"),
    (_case(), _raw(3, "error: internal error (ValueError: x); please report it with /nope"),
     "TRACEBACK"),
    (_case(), _raw(2, "error: f.toml: a\nsecond line\n"), "MULTI-LINE"),
    (_case(), _raw(2, "error: f.toml: " + "x" * 300 + "\n"), "HUGE-ERROR"),
    (_case(), _raw(2, "error: f.toml: bad (got {'a': 1, 'b': 2})\n"), "ECHOES-INPUT"),
    (_case(), _raw(2, "error: something is wrong\n"), "VAGUE-ERROR"),
    (_case(key_names=["mass"]), _raw(2, "error: f.toml: cg: bad\n"), "VAGUE-ERROR"),
    (_case(), _raw(2, "f.toml is bad\n"), "MALFORMED-ERROR"),
    (_case(expect="reject"), _raw(0, stdout="{}"), "SUSPICIOUS-ACCEPT"),
    (_case(expect="reject"), _raw(1, "error: solver failed at t = 0 s\n"), "LATE-REJECT"),
    (_case(expect="accept"), _raw(2, "error: f.toml: x: unknown key\n"), "FALSE-REJECT"),
    (_case(argv=["info", "f.toml", "--json"]), _raw(0, stdout='{"a": NaN}'), "BAD-JSON"),
    (_case(argv=["info", "f.toml", "--json"]), _raw(0, stdout='WARNING\n{"a": 1}'),
     "BAD-JSON"),
    (_case(), _raw(1, "partial result up to t = 1 s saved\nerror: solver failed\n"),
     "SOLVER-FAILURE"),
])
def test_oracle_classes(case, raw, outcome):
    assert classify(case, raw)[0] == outcome
