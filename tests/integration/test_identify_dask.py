"""Identification with its finite differences on Dask workers gives the fit of the serial
identification, number for number."""

import pytest

from vehdyn.sweep.cluster import dask_client
from vehdyn.validation.case import load_case
from vehdyn.validation.identify import identify

from .test_identify import write_case

pytestmark = pytest.mark.slow


def test_finite_differences_on_two_workers_give_the_serial_fit(tmp_path):
    case, _ = write_case(tmp_path, noise=0.01)
    text = (tmp_path / "case.toml").read_text().replace("max_evaluations = 30",
                                                        "max_evaluations = 2")
    (tmp_path / "case.toml").write_text(text)
    case = load_case(tmp_path)
    serial = identify(case)
    with dask_client(workers=2) as client:
        parallel = identify(case, client=client)
    assert [(e.key, e.value, e.half_width) for e in parallel.estimates] == \
        [(e.key, e.value, e.half_width) for e in serial.estimates]
    assert parallel.train_rms == serial.train_rms
    # residual evaluations, each with the 2 simulations of its Jacobian
    assert parallel.evaluations == serial.evaluations >= 3
