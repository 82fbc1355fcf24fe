"""Spectra of result channels."""

from __future__ import annotations

import numpy as np
from scipy.signal import welch


def welch_psd(time: np.ndarray, signal: np.ndarray, segment_duration: float = 10.0):
    """One-sided power spectral density by Welch's method (Hann window, 50 % overlap).

    The mean is removed (linear detrend) as for the seed's Fig. 14 (PSD of the hull CG
    displacement).

    Args:
        time: equally spaced sample times [s]
        signal: samples [unit]
        segment_duration: length of one Welch segment [s], shortened to the record if needed
    Returns:
        frequency [Hz], PSD [unit^2/Hz]
    """
    if len(time) < 4:
        return np.zeros(1), np.zeros(1)
    fs = 1.0 / float(np.median(np.diff(time)))
    nperseg = int(min(len(signal), max(8, round(segment_duration * fs))))
    return welch(signal, fs=fs, nperseg=nperseg, detrend="linear")


def power_bandwidth(frequency: np.ndarray, psd: np.ndarray, fraction: float = 0.999) -> float:
    """The frequency below which `fraction` of the signal's power lies (for the range of a
    spectrum plot: above it the PSD is orders of magnitude down and shows nothing).

    Args:
        frequency: equally spaced frequencies from 0 [Hz]
        psd: power spectral density [unit^2/Hz]
        fraction: share of the power (the integral of the PSD) to include, 0 < fraction <= 1 [-]
    Returns:
        the lowest frequency of the grid with at least that share below it [Hz] (the highest
        frequency for a signal without power)
    """
    if not 0.0 < fraction <= 1.0:
        raise ValueError(f"fraction must be in (0, 1], got {fraction}")
    cumulative = np.cumsum(psd)
    if cumulative[-1] <= 0.0:
        return float(frequency[-1])
    return float(frequency[np.searchsorted(cumulative, fraction * cumulative[-1])])
