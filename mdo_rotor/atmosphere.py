"""International Standard Atmosphere (ISO 2533:1975, identical to the U.S. Standard Atmosphere 1976
up to 86 km geometric altitude).

Temperature is piecewise linear in geopotential altitude H; pressure follows from hydrostatic
balance of a perfect gas in each layer:

- lapse rate L != 0:  p = p_b (T_b / T)**(g0 / (R L)),  T = T_b + L (H - H_b)
- isothermal layer:   p = p_b exp(-g0 (H - H_b) / (R T_b))

with rho = p / (R T) and a = sqrt(gamma R T). Geometric altitude z converts to geopotential
altitude with H = r0 z / (r0 + z). A temperature offset (ISA + dT) shifts T at constant pressure,
the usual hot/cold-day convention.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

G0 = 9.80665  # m/s**2, standard gravity
# J/(kg K): the U.S. Standard Atmosphere 1976's R* / M0 = 8314.32 / 28.9644, with which its
# tabulated pressures (22632.06 Pa at 11 km, ...) were computed.
GAS_CONSTANT = 8314.32 / 28.9644
GAMMA = 1.4
EARTH_RADIUS = 6356766.0  # m, for geopotential altitude
SEA_LEVEL_TEMPERATURE = 288.15  # K
SEA_LEVEL_PRESSURE = 101325.0  # Pa
# The standard's tabulated sea-level density and speed of sound (ISO 2533 Table 7): the defaults
# of every analysis input (isa(0.0) reproduces them to 2e-7 and 1e-7).
SEA_LEVEL_DENSITY = 1.225  # kg/m**3
SEA_LEVEL_SPEED_OF_SOUND = 340.294  # m/s

# Layer bases: geopotential altitude (m) and lapse rate (K/m), ISO 2533 Table 4.
_LAYER_BASES = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0])
_LAPSE_RATES = np.array([-0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020])
MAX_GEOPOTENTIAL_ALTITUDE = _LAYER_BASES[-1]
MIN_GEOPOTENTIAL_ALTITUDE = -5000.0  # the standard tabulates down to -5 km


def _layer_base_states() -> tuple[np.ndarray, np.ndarray]:
    temperatures = [SEA_LEVEL_TEMPERATURE]
    pressures = [SEA_LEVEL_PRESSURE]
    for i, lapse in enumerate(_LAPSE_RATES[:-1]):
        dh = _LAYER_BASES[i + 1] - _LAYER_BASES[i]
        temperatures.append(temperatures[-1] + lapse * dh)
        pressures.append(_pressure_in_layer(pressures[-1], temperatures[-2], lapse, dh))
    return np.array(temperatures), np.array(pressures)


def _pressure_in_layer(p_base, t_base, lapse, dh):
    if lapse == 0.0:
        return p_base * np.exp(-G0 * dh / (GAS_CONSTANT * t_base))
    return p_base * ((t_base + lapse * dh) / t_base) ** (-G0 / (GAS_CONSTANT * lapse))


_BASE_TEMPERATURES, _BASE_PRESSURES = _layer_base_states()


@dataclass(frozen=True)
class AtmosphereState:
    """Air properties at one altitude (SI): temperature K, pressure Pa, density kg/m**3,
    speed of sound m/s."""

    temperature: float
    pressure: float
    density: float
    speed_of_sound: float


def geopotential_altitude(geometric_altitude):
    """H = r0 z / (r0 + z) (m)."""
    z = np.asarray(geometric_altitude, dtype=float)
    return EARTH_RADIUS * z / (EARTH_RADIUS + z)


def isa(altitude, temperature_offset: float = 0.0, *, geopotential: bool = False):
    """ISA state at ``altitude`` (m, geometric unless ``geopotential``); vectorized.

    Parameters
    ----------
    altitude : float or array_like
        Altitude in m.
    temperature_offset : float
        ISA deviation dT (K) added to the standard temperature at the standard pressure.
    geopotential : bool
        Treat ``altitude`` as geopotential altitude.

    Returns
    -------
    AtmosphereState
        Scalars for scalar input, arrays otherwise.

    Raises
    ------
    ValueError
        Outside -5 km to 84.852 km geopotential altitude, or a non-physical temperature.
    """
    h = np.asarray(altitude, dtype=float)
    if not geopotential:
        h = geopotential_altitude(h)
    if np.any(~np.isfinite(h)) or np.any(h < MIN_GEOPOTENTIAL_ALTITUDE) or np.any(h > MAX_GEOPOTENTIAL_ALTITUDE):
        raise ValueError(
            f"altitude must lie between {MIN_GEOPOTENTIAL_ALTITUDE:g} m and "
            f"{MAX_GEOPOTENTIAL_ALTITUDE:g} m geopotential (the ISA's range), got {altitude}")
    layer = np.clip(np.searchsorted(_LAYER_BASES, h, side="right") - 1, 0, len(_LAPSE_RATES) - 1)
    lapse = _LAPSE_RATES[layer]
    dh = h - _LAYER_BASES[layer]
    t_base = _BASE_TEMPERATURES[layer]
    temperature = t_base + lapse * dh
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(lapse == 0.0, 1.0, temperature / t_base)
        exponent = np.where(lapse == 0.0, 0.0, -G0 / (GAS_CONSTANT * np.where(lapse == 0.0, 1.0, lapse)))
        pressure = _BASE_PRESSURES[layer] * np.where(
            lapse == 0.0, np.exp(-G0 * dh / (GAS_CONSTANT * t_base)), ratio**exponent)
    temperature = temperature + temperature_offset
    if np.any(temperature <= 0.0):
        raise ValueError(f"temperature offset {temperature_offset} K gives a non-physical temperature")
    density = pressure / (GAS_CONSTANT * temperature)
    speed_of_sound = np.sqrt(GAMMA * GAS_CONSTANT * temperature)
    if np.ndim(altitude) == 0:
        return AtmosphereState(float(temperature), float(pressure), float(density), float(speed_of_sound))
    return AtmosphereState(temperature, pressure, density, speed_of_sound)
