"""The Dryden turbulence's power spectra against the specs' |H(jω)|².

Run by CTest ("environment: Welch PSD ...", tests/environment/tests.cmake),
not by the package suite (the name does not match test_*.py): it needs the
test-only executable environment_turbulence_series (F111_TURBULENCE_SERIES).

The expected spectra are written here from MIL-F-8785C §3.7 and
MIL-HDBK-1797 §B.4 (Dryden forms, one-sided: σ² = ∫₀^∞ Φ(ω) dω), not taken
from the library. For each channel the Welch estimate (SciPy) must match
the spectrum, aliased at the sampling rate, in level (the DC level for
u, v, w, p; the whole band for all six), in corner frequency (a fit of the
spectrum's form: V/L) and in roll-off (the log-log slope a decade above the
corner). A one-sided vs two-sided slip in the noise scaling changes the
level by π and fails the level checks by a factor of 20 over their
tolerance.
"""

import math
import os
import pathlib
import subprocess

import numpy as np
import pandas as pd
import pytest
from scipy import optimize, signal

TAS = 200.0  # m/s
SPAN = 19.2  # m
STEP = 1.0 / 60.0  # s, the simulation rate
SAMPLES = 2**19  # 8738 s: about 12 000 correlation times of u
NPERSEG = 2**13  # 137 s segments: 0.0073 Hz bins, 127 segments (50 % overlap)
SIGMA = (2.0, 1.5, 1.0)  # σ_u, σ_v, σ_w, m/s
LENGTH_8785C = (150.0, 100.0, 80.0)  # L_u, L_v, L_w, m (MIL-F-8785C definitions)

FS = 1.0 / STEP
CHANNELS = ("u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps")


def spec_lengths(spec):
    """MIL-HDBK-1797 defines L_v and L_w as half MIL-F-8785C's."""
    lu, lv, lw = LENGTH_8785C
    return (lu, lv / 2.0, lw / 2.0) if spec == "mil_hdbk_1797" else (lu, lv, lw)


def longitudinal(sigma, length, omega):
    x = length * omega / TAS
    return sigma**2 * 2.0 * length / (math.pi * TAS) / (1.0 + x**2)


def transverse(spec, sigma, length, omega):
    """Φ_v, Φ_w: MIL-F-8785C's form in L, MIL-HDBK-1797's in 2L."""
    if spec == "mil_hdbk_1797":
        x = length * omega / TAS
        return (sigma**2 * 2.0 * length / (math.pi * TAS) * (1.0 + 12.0 * x**2)
                / (1.0 + 4.0 * x**2) ** 2)
    x = length * omega / TAS
    return sigma**2 * length / (math.pi * TAS) * (1.0 + 3.0 * x**2) / (1.0 + x**2) ** 2


def spectra(spec):
    """The six one-sided spectra Φ(ω), ω in rad/s."""
    su, sv, sw = SIGMA
    lu, lv, lw = spec_lengths(spec)
    lw_8785c = 2.0 * lw if spec == "mil_hdbk_1797" else lw
    b = SPAN

    def phi_w(omega):
        return transverse(spec, sw, lw, omega)

    def phi_v(omega):
        return transverse(spec, sv, lv, omega)

    def phi_p(omega):
        x = 4.0 * b * omega / (math.pi * TAS)
        return (sw**2 / (TAS * lw_8785c) * 0.8 * (math.pi * lw_8785c / (4.0 * b)) ** (1.0 / 3.0)
                / (1.0 + x**2))

    def phi_q(omega):
        x = 4.0 * b * omega / (math.pi * TAS)
        return (omega / TAS) ** 2 / (1.0 + x**2) * phi_w(omega)

    def phi_r(omega):
        x = 3.0 * b * omega / (math.pi * TAS)
        return (omega / TAS) ** 2 / (1.0 + x**2) * phi_v(omega)

    return {
        "u_mps": lambda omega: longitudinal(su, lu, omega),
        "v_mps": phi_v,
        "w_mps": phi_w,
        "p_radps": phi_p,
        "q_radps": phi_q,
        "r_radps": phi_r,
    }


def sampled_psd_per_hz(phi, f):
    """One-sided PSD per Hz of the process sampled at FS: 2π Φ(2π f)
    folded from every alias f + k·FS."""
    total = np.zeros_like(f)
    for k in range(-200, 201):
        total += 2.0 * math.pi * phi(2.0 * math.pi * np.abs(f + k * FS))
    return total


def corner_hz(spec, channel):
    """Where the spectrum's form turns over: V/L for the velocities (L in
    MIL-F-8785C's definition), πV/4b and πV/3b for p, q, r."""
    lu, lv, lw = LENGTH_8785C
    return {
        "u_mps": TAS / lu,
        "v_mps": TAS / lv,
        "w_mps": TAS / lw,
        "p_radps": math.pi * TAS / (4.0 * SPAN),
        "q_radps": math.pi * TAS / (4.0 * SPAN),
        "r_radps": math.pi * TAS / (3.0 * SPAN),
    }[channel] / (2.0 * math.pi)


@pytest.fixture(scope="module", params=["mil_f_8785c", "mil_hdbk_1797"])
def series(request, tmp_path_factory):
    spec = request.param
    tool = os.environ.get("F111_TURBULENCE_SERIES")
    assert tool, "F111_TURBULENCE_SERIES must name environment_turbulence_series"
    out = pathlib.Path(tmp_path_factory.mktemp(spec)) / "series.csv"
    lu, lv, lw = spec_lengths(spec)
    subprocess.run(
        [tool, str(out), f"spec={spec}", "sigma={},{},{}".format(*SIGMA),
         f"length={lu!r},{lv!r},{lw!r}", f"tas={TAS!r}", f"span={SPAN!r}", f"step={STEP!r}",
         f"samples={SAMPLES}", "seed=20261219"],
        check=True)
    data = pd.read_csv(out)
    assert len(data) == SAMPLES
    return spec, data


def welch(x):
    return signal.welch(x, fs=FS, window="hann", nperseg=NPERSEG, detrend="constant")


def band_ratio(f, measured, expected, lo, hi):
    band = (f >= lo) & (f <= hi)
    assert band.sum() >= 5, (lo, hi)
    return float(np.mean(measured[band]) / np.mean(expected[band]))


@pytest.mark.parametrize("channel", ["u_mps", "v_mps", "w_mps", "p_radps"])
def test_dc_level(series, channel):
    """Below a quarter of the corner the spectrum is its DC level:
    σ² 2L/πV for u (one-sided), σ² L/πV for v, w. About 7 bins × 127
    segments: a standard error near 4 %; 15 % tolerance; π would be 214 %."""
    spec, data = series
    f, measured = welch(data[channel].to_numpy())
    expected = sampled_psd_per_hz(spectra(spec)[channel], f)
    ratio = band_ratio(f, measured, expected, f[1], corner_hz(spec, channel) / 4.0)
    assert ratio == pytest.approx(1.0, abs=0.15), f"{spec} {channel}: DC ratio {ratio:.3f}"


@pytest.mark.parametrize("channel", CHANNELS)
def test_level_across_the_band(series, channel):
    """The measured/expected ratio in log-spaced bands from the corner/30
    to FS/4: each band within 12 % (every band holds ≥ 20 bins, a standard
    error ≤ 2.5 %)."""
    spec, data = series
    f, measured = welch(data[channel].to_numpy())
    expected = sampled_psd_per_hz(spectra(spec)[channel], f)
    lo = max(corner_hz(spec, channel) / 30.0, 20 * f[1])
    edges = np.geomspace(lo, FS / 4.0, 12)
    for a, b in zip(edges[:-1], edges[1:]):
        if ((f >= a) & (f <= b)).sum() < 20:
            continue
        ratio = band_ratio(f, measured, expected, a, b)
        assert ratio == pytest.approx(1.0, abs=0.12), (
            f"{spec} {channel}: {a:.3g}-{b:.3g} Hz ratio {ratio:.3f}")


def fitted_corner(f, measured, spec, channel):
    """Fits the channel's spectral form, aliased at FS like the record, with
    its level and corner free."""
    fc = corner_hz(spec, channel)
    band = (f > 0) & (f <= min(10.0 * fc, FS / 4.0))
    aliases = np.arange(-200, 201)[:, None] * FS

    def first_order(x2):
        return 1.0 / (1.0 + x2)

    def dryden_transverse(x2):
        return (1.0 + 3.0 * x2) / (1.0 + x2) ** 2

    form = first_order if channel in ("u_mps", "p_radps") else dryden_transverse

    def model(freq, log_level, corner):
        x2 = ((freq[None, :] + aliases) / corner) ** 2
        return log_level + np.log(form(x2).sum(axis=0))

    (log_level, corner), _ = optimize.curve_fit(
        model, f[band], np.log(measured[band]), p0=[np.log(measured[1]), fc])
    return corner


@pytest.mark.parametrize("channel", ["u_mps", "v_mps", "w_mps", "p_radps"])
def test_corner(series, channel):
    """The fitted corner is V/L (u, v, w) or πV/4b (p) within 5 %."""
    spec, data = series
    f, measured = welch(data[channel].to_numpy())
    corner = fitted_corner(f, measured, spec, channel)
    assert corner == pytest.approx(corner_hz(spec, channel), rel=0.05), (
        f"{spec} {channel}: corner {corner:.4f} Hz")


@pytest.mark.parametrize("channel", CHANNELS)
def test_roll_off(series, channel):
    """The log-log slope over the decade from 3× the corner (capped at FS/4)
    matches the expected spectrum's (about −2, −20 dB/decade; −2 also for q
    and r beyond their span filters) within 0.12."""
    spec, data = series
    f, measured = welch(data[channel].to_numpy())
    expected = sampled_psd_per_hz(spectra(spec)[channel], f)
    fc = corner_hz(spec, channel)
    if channel in ("q_radps", "r_radps"):
        fc = max(fc, corner_hz(spec, "w_mps"))
    lo, hi = 3.0 * fc, min(30.0 * fc, FS / 4.0)
    band = (f >= lo) & (f <= hi)
    slope_measured = np.polyfit(np.log(f[band]), np.log(measured[band]), 1)[0]
    slope_expected = np.polyfit(np.log(f[band]), np.log(expected[band]), 1)[0]
    assert slope_expected < -1.0  # a roll-off, not a flat band
    assert slope_measured == pytest.approx(slope_expected, abs=0.12), (
        f"{spec} {channel}: slope {slope_measured:.3f} vs {slope_expected:.3f}")


def test_variance(series):
    """The record's variance against ∫ Φ: u, v, w within 3 %."""
    spec, data = series
    for channel, sigma in zip(CHANNELS[:3], SIGMA):
        sampled = float(np.std(data[channel].to_numpy()))
        assert sampled == pytest.approx(sigma, rel=0.03), f"{spec} {channel}: σ {sampled:.4f}"


def rate_response(spec, channel, omega):
    """H(jω) of a gust rate on its velocity, from the physics: in a frozen
    field ∂/∂x = (1/V) d/dt, and Etkin's q_g = −∂w_g/∂x, r_g = +∂v_g/∂x,
    lagged by the spec's (1 + 4b s/πV) and (1 + 3b s/πV)."""
    if channel == "q_radps":
        return -1j * omega / TAS / (1.0 + 1j * omega * 4.0 * SPAN / (math.pi * TAS))
    return 1j * omega / TAS / (1.0 + 1j * omega * 3.0 * SPAN / (math.pi * TAS))


@pytest.mark.parametrize("velocity,rate", [("w_mps", "q_radps"), ("v_mps", "r_radps")])
def test_cross_spectrum_phase(series, velocity, rate):
    """The phase of the velocity–rate cross-spectrum (SciPy's csd(x, y) is
    E[conj X · Y], so its phase is arg H) against arg H(jω): −90° − atan(ωc)
    for q on w, +90° − atan(ωc) for r on v. A sign slip is 180° off; the
    band stops at 3 Hz, a tenth of Nyquist, where aliasing is negligible."""
    spec, data = series
    f, pxy = signal.csd(data[velocity].to_numpy(), data[rate].to_numpy(), fs=FS, window="hann",
                        nperseg=NPERSEG, detrend="constant")
    band = (f >= 0.1) & (f <= 3.0)
    expected = np.angle(rate_response(spec, rate, 2.0 * math.pi * f[band]))
    error = np.degrees(np.angle(np.exp(1j * (np.angle(pxy[band]) - expected))))
    worst = float(np.max(np.abs(error)))
    assert worst < 2.0, f"{spec} {velocity}-{rate}: phase off by up to {worst:.2f} deg"
