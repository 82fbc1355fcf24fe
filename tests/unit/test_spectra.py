import numpy as np
import pytest

from vehdyn.analysis.spectra import power_bandwidth, welch_psd


def test_welch_psd_of_a_sine_peaks_at_its_frequency_and_integrates_to_its_power():
    """Parseval for a stationary signal: the PSD integral is the variance A^2 / 2."""
    t = np.arange(0.0, 200.0, 0.01)
    amplitude, freq = 0.02, 1.5
    f, psd = welch_psd(t, amplitude * np.sin(2 * np.pi * freq * t) + 0.3 + 0.001 * t)
    assert f[np.argmax(psd)] == pytest.approx(freq, abs=0.1)
    assert psd.sum() * (f[1] - f[0]) == pytest.approx(amplitude**2 / 2, rel=0.02)


def test_power_bandwidth_holds_the_asked_share_of_the_power():
    """Two sines of equal amplitude at 1 and 3 Hz: half the power lies at or below 1 Hz, all
    of it (99.9 %) at 3 Hz; the spectrum beyond holds only leakage."""
    t = np.arange(0.0, 200.0, 0.01)
    f, psd = welch_psd(t, np.sin(2 * np.pi * 1.0 * t) + np.sin(2 * np.pi * 3.0 * t))
    assert power_bandwidth(f, psd, 0.4) == pytest.approx(1.0, abs=0.1)
    assert power_bandwidth(f, psd, 0.999) == pytest.approx(3.0, abs=0.2)
    assert power_bandwidth(f, np.zeros_like(f)) == f[-1]
    with pytest.raises(ValueError, match="fraction"):
        power_bandwidth(f, psd, 0.0)
