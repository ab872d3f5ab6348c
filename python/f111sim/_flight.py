"""f111sim.Flight: the steppable C++ f111::Flight (f111/sim/flight.h)."""

import collections.abc
import os

from . import _f111sim
from ._results import Fields, TrimResult, _dataframe


def _mapping(value):
    """A Fields (Flight.state, Flight.inputs) or any mapping as a dict; anything else as is."""
    return dict(value) if isinstance(value, collections.abc.Mapping) else value


class Flight:
    """A flight you step yourself, from a converged trim (f111sim.trim) or
    from any state (Flight.from_state).

    step(n=1) flies n steps with the active manoeuvre (or the controls in
    force); step(stick_lon=..., stick_lat=..., pedal=..., throttle=...)
    flies under your controls (the ones not given stay as they are), which
    ends the active manoeuvre; command(spec) starts a manoeuvre given as the
    same dict as a scenario's manoeuvre entry; advance_to(t_s) steps to a
    time. Each returns the status ("flying" while it flies). Multi-step
    calls release the GIL and honour Ctrl-C. state, sample, inputs are
    snapshots (taken when read; they do not change under you); unknown names
    fail loudly. get_state()/set_state() checkpoint and branch (snapshots
    pickle and deep-copy); reset() goes back to the start. One Flight per
    thread; Flights in different threads run in parallel. environment is a
    scenario's "environment" dict (wind, shear, gusts, turbulence;
    docs/scenarios.md); None is the report's still air. gains is the
    controller gain schedule: "report" (Table 6, the default, as in C++),
    "tuned" (the shipped schedule for the trim's database) or a schedule
    file (docs/gain_schedules.md). unflown_axes: the axes a commanded
    manoeuvre does not fly are held wings level and at the start speed
    ("hold_wings_and_speed", the default, as in C++: a pull-up out of a turn
    rolls out), or keep their controls as the report's scenarios do
    ("held_controls"). Every number is checked: NaN, infinity or a value out
    of its range raises InputError.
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

    @classmethod
    def from_state(cls, state, inputs, *, sweep_deg, database="windtunnel", drag_index=0.0,
                   data_dir=None, rate_hz=60.0, output_rate_hz=10.0,
                   unflown_axes="hold_wings_and_speed", transfer_time_constant_s=1.0, record=True,
                   environment=None, gains="report"):
        """A flight from any aircraft state with the controls in force, as
        C++'s Flight(model, state, inputs) allows: `state` is a mapping of
        every name of Flight.state (another flight's state, edited) or a
        sequence in that order (Flight.state_vector); `inputs` a mapping of
        stick_lon, stick_lat, pedal and throttle (Flight.inputs). The
        aircraft is `database` (a variant name or an f111sim.Database) with
        the wing at `sweep_deg` and the weapons' `drag_index`; the other
        keywords are Flight()'s. A NaN or infinite value, an unknown or
        missing name, a control outside its travel, or a state the model
        cannot evaluate (altitude outside the atmosphere, V <= 1 m/s)
        raises InputError."""
        flight = cls.__new__(cls)
        flight._native = _f111sim._Flight.from_state(
            _mapping(state), _mapping(inputs), database=database, data_dir=data_dir,
            sweep_deg=sweep_deg, drag_index=drag_index, rate_hz=rate_hz,
            output_rate_hz=output_rate_hz, unflown_axes=unflown_axes,
            transfer_time_constant_s=transfer_time_constant_s, record=record,
            environment=environment, gains=os.fspath(gains))
        return flight

    def step(self, n=1, *, stick_lon=None, stick_lat=None, pedal=None, throttle=None):
        """Flies n steps (1 or more); returns the status. With no controls
        given the active manoeuvre (or, with none, the controls in force)
        flies them; with any of stick_lon (-1 full aft to 0.64 full
        forward), stick_lat and pedal (-1 to 1), throttle (lever, 1 to 15)
        the pilot does, the others staying as they are, and the active
        manoeuvre ends. A control that is NaN or outside its travel raises
        InputError before any step."""
        return self._native.step(n, stick_lon=stick_lon, stick_lat=stick_lat, pedal=pedal,
                                 throttle=throttle)

    def advance_to(self, t_s):
        """Steps until time_s reaches t_s (to within half a step) or the
        flight ends; returns the status. A time already passed, NaN or
        infinity raises InputError."""
        return self._native.advance_to(t_s)

    def command(self, spec, bumpless=True):
        """Starts a manoeuvre now, given as the same dict as a scenario's
        manoeuvre entry (docs/scenarios.md; a typo or bad value raises
        InputError with its JSON pointer); ends the active one. With
        bumpless the controls stay continuous (transfer_time_constant_s).
        Returns the status."""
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

    status = property(lambda self: self._native.status,
                      doc='The status name: "flying", "ground_contact", "interrupted", ...')
    failure = property(lambda self: self._native.failure,
                       doc="Why the flight ended (kind, reason, time_s, manoeuvre, state), or "
                           "None while it flies.")
    time_s = property(lambda self: self._native.time_s, doc="The flight's time, s.")
    steps = property(lambda self: self._native.steps, doc="The steps flown since the start.")
    dt_s = property(lambda self: self._native.dt_s, doc="The step, s (1 / rate_hz).")
    done = property(lambda self: self._native.done,
                    doc="True with no active manoeuvre, or when it has flown its duration.")

    def history(self):
        """The samples so far at the output rate, one read-only array per
        all.csv column (empty with record=False)."""
        return Fields(self._native._history(), "column")

    def to_pandas(self):
        """history() as a pandas.DataFrame in all.csv's order."""
        return _dataframe(self.history(), _f111sim.ALL_COLUMNS)

    def get_state(self):
        """A snapshot of the whole flight (an f111sim.FlightSnapshot: time,
        aircraft, controls, the active manoeuvre with every controller and
        filter, the air) for set_state. It deep-copies and pickles."""
        return self._native.get_state()

    def set_state(self, snapshot):
        """Restores a snapshot of this flight, or of one with the same start,
        model and options (an unpickled one is rebuilt by replaying the
        calls that led to it); stepping on is bit-identical. The history
        is kept as it is. Anything else raises InputError."""
        self._native.set_state(snapshot)

    def reset(self):
        """Back to the flight's start: its trim or from_state state and
        controls at t = 0, no manoeuvre, status flying (a failure cleared),
        the history emptied. The same calls then fly bit-identically."""
        self._native.reset()

    def __repr__(self):
        return f"Flight(t={self.time_s:.3f} s, status={self.status!r})"
