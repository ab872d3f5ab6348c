"""f111sim.Flight: the steppable C++ f111::Flight (f111/sim/flight.h)."""

import os

from . import _f111sim
from ._results import Fields, TrimResult, _dataframe


class Flight:
    """A flight you step yourself, from a converged trim (f111sim.trim).

    step(n=1) flies n steps with the active manoeuvre (or the controls in
    force); step(stick_lon=..., stick_lat=..., pedal=..., throttle=...)
    flies under your controls (the ones not given stay as they are), which
    ends the active manoeuvre; command(spec) starts a manoeuvre given as the
    same dict as a scenario's manoeuvre entry; advance_to(t_s) steps to a
    time. Each returns the status ("flying" while it flies). Multi-step
    calls release the GIL and honour Ctrl-C. state, sample, inputs are
    snapshots (taken when read; they do not change under you); unknown names
    fail loudly. One Flight per thread; Flights in different threads run in
    parallel. environment is a scenario's "environment" dict (wind, shear,
    gusts, turbulence; docs/scenarios.md); None is the report's still air.
    gains is the controller gain schedule: "report" (Table 6, the default,
    as in C++), "tuned" (the shipped schedule for the trim's database) or a
    schedule file (docs/gain_schedules.md). unflown_axes: the axes a
    commanded manoeuvre does not fly are held wings level and at the start
    speed ("hold_wings_and_speed", the default, as in C++: a pull-up out of
    a turn rolls out), or keep their controls as the report's scenarios do
    ("held_controls").
    """

    def __init__(self, trim, *, rate_hz=60.0, output_rate_hz=10.0,
                 unflown_axes="hold_wings_and_speed", transfer_time_constant_s=1.0, record=True,
                 environment=None, gains="report"):
        if not isinstance(trim, TrimResult):
            raise TypeError(f"Flight needs an f111sim.trim(...) result, got {type(trim).__name__}")
        self._native = _f111sim._Flight(trim._native, rate_hz=rate_hz,
                                        output_rate_hz=output_rate_hz, unflown_axes=unflown_axes,
                                        transfer_time_constant_s=transfer_time_constant_s,
                                        record=record, environment=environment,
                                        gains=os.fspath(gains))

    def step(self, n=1, *, stick_lon=None, stick_lat=None, pedal=None, throttle=None):
        return self._native.step(n, stick_lon=stick_lon, stick_lat=stick_lat, pedal=pedal,
                                 throttle=throttle)

    def advance_to(self, t_s):
        return self._native.advance_to(t_s)

    def command(self, spec, bumpless=True):
        return self._native.command(spec, bumpless)

    @property
    def state(self):
        """The aircraft state by name (alpha_rad, ..., mass_kg, x15, ...), SI."""
        return Fields(self._native._state, "state")

    @property
    def state_vector(self):
        """The state as a read-only NumPy array in the order of state (a copy
        taken now, so stepping does not change it)."""
        return self._native._state_vector

    @property
    def sample(self):
        """The current instant keyed like all.csv."""
        return Fields(self._native._sample, "column")

    @property
    def inputs(self):
        """The controls in force: stick_lon, stick_lat, pedal, throttle."""
        return Fields(self._native._inputs, "input")

    status = property(lambda self: self._native.status)
    failure = property(lambda self: self._native.failure)
    time_s = property(lambda self: self._native.time_s)
    steps = property(lambda self: self._native.steps)
    dt_s = property(lambda self: self._native.dt_s)
    done = property(lambda self: self._native.done)

    def history(self):
        """The samples so far at the output rate, one read-only array per
        all.csv column (empty with record=False)."""
        return Fields(self._native._history(), "column")

    def to_pandas(self):
        return _dataframe(self.history(), _f111sim.ALL_COLUMNS)

    def get_state(self):
        """A snapshot of the whole flight (FlightSnapshot) for set_state."""
        return self._native.get_state()

    def set_state(self, snapshot):
        self._native.set_state(snapshot)

    def __repr__(self):
        return f"Flight(t={self.time_s:.3f} s, status={self.status!r})"
