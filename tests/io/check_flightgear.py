"""FlightGear native-fdm output (issue 20): a UDP listener on 127.0.0.1
receives `f111sim run --flightgear`'s packets and decodes them with the
FGNetFDM version 24 layout written here from FlightGear's net_fdm.hxx (not
from src/io): version, size, and per packet the position and attitude
against all.csv through the independent geodetic reading, α, β, airspeed.
With --pacing, `--realtime` flights: 5 s at x1 and Appendix E at x16 take
their wall time, and the packets their cadence, within 5 %.

usage: check_flightgear.py F111SIM SOURCE_DIR WORK_DIR [--pacing]
"""
import json
import math
import os
import shutil
import socket
import statistics
import struct
import subprocess
import sys
import threading
import time

import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from viz_reference import AMBERLEY, FT, Placement, metres_apart  # noqa: E402

APP, SOURCE, WORK = (os.path.abspath(p) for p in sys.argv[1:4])
PACING = "--pacing" in sys.argv[4:]
FAILURES = []

# FGNetFDM v24, big-endian: version, padding; longitude, latitude, altitude
# (double); agl, phi, theta, psi, alpha, beta; phidot, thetadot, psidot,
# vcas, climb_rate, v_north, v_east, v_down, v_body_u, v_body_v, v_body_w;
# A_X/Y/Z_pilot; stall_warning, slip_deg; num_engines, eng_state[4], rpm,
# fuel_flow, fuel_px, egt, cht, mp_osi, tit, oil_temp, oil_px [4 each];
# num_tanks, fuel_quantity[4]; num_wheels, wow[3], gear_pos, gear_steer,
# gear_compression [3 each]; cur_time, warp, visibility; elevator,
# elevator_trim_tab, left/right_flap, left/right_aileron, rudder,
# nose_wheel, speedbrake, spoilers.
LAYOUT = ">II3d6f11f3f2fI4I" + "4f" * 9 + "I4fI3I3f3f3fIif10f"
NAMES = (["version", "padding", "longitude", "latitude", "altitude", "agl", "phi", "theta", "psi",
          "alpha", "beta", "phidot", "thetadot", "psidot", "vcas", "climb_rate", "v_north",
          "v_east", "v_down", "v_body_u", "v_body_v", "v_body_w", "a_x", "a_y", "a_z",
          "stall_warning", "slip_deg", "num_engines"]
         + [f"eng_state{i}" for i in range(4)]
         + [f"{name}{i}" for name in ("rpm", "fuel_flow", "fuel_px", "egt", "cht", "mp_osi",
                                      "tit", "oil_temp", "oil_px") for i in range(4)]
         + ["num_tanks"] + [f"fuel_quantity{i}" for i in range(4)]
         + ["num_wheels"] + [f"wow{i}" for i in range(3)]
         + [f"{name}{i}" for name in ("gear_pos", "gear_steer", "gear_compression")
            for i in range(3)]
         + ["cur_time", "warp", "visibility", "elevator", "elevator_trim_tab", "left_flap",
            "right_flap", "left_aileron", "right_aileron", "rudder", "nose_wheel", "speedbrake",
            "spoilers"])
assert struct.calcsize(LAYOUT) == 408 and len(NAMES) == len(struct.unpack(LAYOUT, bytes(408)))


def check(condition, message):
    if not condition:
        FAILURES.append(message)


class Listener:
    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.packets = []  # (arrival, bytes)
        self.running = True
        self.thread = threading.Thread(target=self.receive)
        self.thread.start()

    def receive(self):
        while self.running:
            try:
                data = self.sock.recv(4096)
            except socket.timeout:
                continue
            self.packets.append((time.monotonic(), data))

    def stop(self):
        time.sleep(0.3)
        self.running = False
        self.thread.join()
        self.sock.close()


def isa_calibrated_airspeed_kn(altitude_ft, mach):
    """Calibrated airspeed written from the physics, not from src/io: the
    impact pressure of subsonic isentropic flow, qc = p ((1 + 0.2 M²)^3.5 − 1),
    and the airspeed that gives the same qc at sea level,
    CAS = a0 √(5 ((qc/p0 + 1)^(2/7) − 1)). The atmosphere is the one the
    aircraft flies in, the report's standard (Appendix B): the static pressure
    of eq. B1 below 16 400 ft, p = p0 exp(−3.832e-5 h[ft]) (0.45 % under the
    ISA's at 2400 ft), and a0 of its sea level, √(1.4 · 286.7 · 288.16)
    (0.06 % under the ISA's 340.29 m/s), so that CAS = TAS at sea level."""
    p0 = 101325.0
    a0 = math.sqrt(1.4 * 286.7 * 288.16)
    assert altitude_ft < 16400.0, "eq. B1's layer only"
    pressure = p0 * math.exp(-3.832e-5 * altitude_ft)
    impact = pressure * ((1.0 + 0.2 * mach ** 2) ** 3.5 - 1.0)
    cas_mps = a0 * math.sqrt(5.0 * ((impact / p0 + 1.0) ** (2.0 / 7.0) - 1.0))
    return cas_mps * 3600.0 / 1852.0


def fly(scenario, out, *extra):
    listener = Listener()
    result = subprocess.run([APP, "run", scenario, "--out", out, "--flightgear",
                             f"127.0.0.1:{listener.port}", *extra], capture_output=True, text=True)
    listener.stop()
    check(result.returncode == 0, f"run {scenario}: exit {result.returncode}: {result.stderr}")
    return listener.packets, pd.read_csv(os.path.join(out, "all.csv"))


def check_packets(packets, table, reference_time_s):
    check(len(packets) == len(table), f"{len(packets)} packets for {len(table)} rows")
    placement = Placement(*AMBERLEY)
    worst = {"position_m": 0.0, "altitude_m": 0.0, "angle_rad": 0.0, "speed_rel": 0.0}
    for (_, data), (_, row) in zip(packets, table.iterrows()):
        check(len(data) == 408, f"packet of {len(data)} bytes")
        p = dict(zip(NAMES, struct.unpack(LAYOUT, data)))
        check(p["version"] == 24, f"version {p['version']}")
        lat, lon, h = placement.position(row.xe_m, row.ye_m, row.h_ft * FT)
        roll, pitch, yaw = placement.attitude(lat, lon, math.radians(row.phi_deg),
                                              math.radians(row.theta_deg),
                                              math.radians(row.psi_deg))
        worst["position_m"] = max(worst["position_m"],
                                  metres_apart(p["latitude"], p["longitude"], lat, lon))
        worst["altitude_m"] = max(worst["altitude_m"], abs(p["altitude"] - h))
        for got, expected in ((p["phi"], roll), (p["theta"], pitch), (p["psi"], yaw),
                              (p["alpha"], math.radians(row.alpha_deg)),
                              (p["beta"], math.radians(row.beta_deg))):
            worst["angle_rad"] = max(worst["angle_rad"],
                                     abs(math.remainder(got - expected, 2 * math.pi)))
        speed = math.sqrt(p["v_body_u"] ** 2 + p["v_body_v"] ** 2 + p["v_body_w"] ** 2) * FT
        worst["speed_rel"] = max(worst["speed_rel"], abs(speed / row.tas_mps - 1))
        check(abs(p["agl"] - row.h_ft * FT) < 0.01, f"agl {p['agl']} at {row.t_s}")
        check(p["num_engines"] == 2 and p["eng_state0"] == 2, "engines")
        check(p["cur_time"] == math.floor(reference_time_s + row.t_s), f"cur_time {p['cur_time']}")
        check(abs(p["a_z"] + row.an_g * 9.807 / FT) < 0.01, f"A_Z_pilot {p['a_z']} at {row.t_s}")
        # The climb rate is up, NED's down velocity its negative, in the local
        # frame at the aircraft (tilted from the origin's by the distance over
        # the Earth's radius, so not V sin γ of the origin's frame); still air:
        # the NED speed is the airspeed.
        worst["climb_fps"] = max(worst.get("climb_fps", 0.0), abs(p["climb_rate"] + p["v_down"]))
        ned_speed = math.sqrt(p["v_north"] ** 2 + p["v_east"] ** 2 + p["v_down"] ** 2) * FT
        worst["speed_rel"] = max(worst["speed_rel"], abs(ned_speed / row.tas_mps - 1))
        cas = isa_calibrated_airspeed_kn(row.h_ft, row.mach)
        worst["vcas_rel"] = max(worst.get("vcas_rel", 0.0), abs(p["vcas"] / cas - 1))
    print("worst differences from all.csv:", worst)
    check(worst["position_m"] < 1e-3, f"position off by {worst['position_m']} m")
    check(worst["altitude_m"] < 1e-3, f"altitude off by {worst['altitude_m']} m")
    check(worst["angle_rad"] < 2e-6, f"angles off by {worst['angle_rad']} rad (float precision)")
    # vcas is a float (6e-8) computed from the Mach number all.csv prints to
    # ten digits.
    check(worst["vcas_rel"] < 1e-6, f"vcas off the ISA calibrated airspeed by {worst['vcas_rel']}")
    check(worst["climb_fps"] < 1e-3, f"climb rate off -v_down by {worst['climb_fps']} ft/s")
    # The still air of these runs: the ground speed is the airspeed.
    check(worst["speed_rel"] < 1e-4, f"body velocity off TAS by {worst['speed_rel']}")


def check_appendix_e():
    scenario = os.path.join(SOURCE, "data", "scenarios", "appendix_e.json")
    # Paced x40 (2 s): a burst of 801 datagrams could overflow a default
    # 208 KiB receive buffer on a loaded machine before this thread reads.
    packets, table = fly(scenario, os.path.join(WORK, "appendix_e"), "--realtime=40")
    check_packets(packets, table, 107740800.0)  # 1973-06-01T00:00:00Z
    summary = json.load(open(os.path.join(WORK, "appendix_e", "summary.json")))
    check(summary["flightgear"]["packets_sent"] == len(table), f"summary {summary['flightgear']}")
    check(summary["realtime"]["factor"] == 40, f"summary {summary['realtime']}")
    result = subprocess.run([APP, "run", scenario, "--out", os.path.join(WORK, "unpaced"),
                             "--flightgear", "127.0.0.1:9"], capture_output=True, text=True)
    summary = json.load(open(os.path.join(WORK, "unpaced", "summary.json")))
    check(result.returncode == 0 and "realtime" not in summary, "an unpaced run reports pacing")
    for bad in ("127.0.0.1", "127.0.0.1:0", "127.0.0.1:70000", ":5500", "127.0.0.1:55x"):
        result = subprocess.run([APP, "run", scenario, "--out", os.path.join(WORK, "never"),
                                 "--flightgear", bad], capture_output=True, text=True)
        check(result.returncode == 2 and "--flightgear" in result.stderr
              and not os.path.exists(os.path.join(WORK, "never")), f"--flightgear {bad}: {result}")
    for bad in ("0", "-1", "nan", "2000", "x"):
        result = subprocess.run([APP, "run", scenario, "--out", os.path.join(WORK, "never"),
                                 f"--realtime={bad}"], capture_output=True, text=True)
        check(result.returncode == 2 and "--realtime" in result.stderr, f"--realtime={bad}: {result}")


def check_wind():
    """Issue 28: in a 20 m/s westerly the body-axis velocity is the one
    relative to the air, |v_body| = TAS (FlightGear's uBody, JSBSim's
    AeroUVW), its direction α and β; the NED velocity stays the ground
    velocity, which the wind adds to."""
    document = json.load(open(os.path.join(SOURCE, "data", "scenarios", "appendix_e.json")))
    document["environment"] = {"wind": {"speed_mps": 20, "from_deg": 270}}
    windy = os.path.join(WORK, "westerly.json")
    json.dump(document, open(windy, "w"))
    packets, table = fly(windy, os.path.join(WORK, "westerly"), "--realtime=40")
    check(len(packets) == len(table), f"wind: {len(packets)} packets for {len(table)} rows")
    worst = {"tas_mps": 0.0, "alpha_rad": 0.0, "beta_rad": 0.0, "ground_minus_tas_mps": 0.0}
    for (_, data), (_, row) in zip(packets, table.iterrows()):
        p = dict(zip(NAMES, struct.unpack(LAYOUT, data)))
        u, v, w = (p[name] * FT for name in ("v_body_u", "v_body_v", "v_body_w"))
        speed = math.sqrt(u * u + v * v + w * w)
        worst["tas_mps"] = max(worst["tas_mps"], abs(speed - row.tas_mps))
        worst["alpha_rad"] = max(worst["alpha_rad"],
                                 abs(math.atan2(w, u) - math.radians(row.alpha_deg)))
        worst["beta_rad"] = max(worst["beta_rad"],
                                abs(math.asin(v / speed) - math.radians(row.beta_deg)))
        ground = math.sqrt(p["v_north"] ** 2 + p["v_east"] ** 2 + p["v_down"] ** 2) * FT
        worst["ground_minus_tas_mps"] = max(worst["ground_minus_tas_mps"],
                                            abs(ground - row.tas_mps))
    print("wind: worst differences:", worst)
    check(worst["tas_mps"] < 0.1, f"wind: |v_body| off TAS by {worst['tas_mps']} m/s")
    check(worst["alpha_rad"] < 1e-5 and worst["beta_rad"] < 1e-5,
          f"wind: v_body's direction off alpha/beta by {worst}")
    # The first packet, heading north wings level: the westerly blows east.
    first = dict(zip(NAMES, struct.unpack(LAYOUT, packets[0][1])))
    check(abs(first["v_east"] * FT - table.wind_e_mps.iloc[0]) < 0.1
          and abs(table.wind_e_mps.iloc[0] - 20.0) < 1e-6,
          f"wind: v_east {first['v_east'] * FT} m/s, wind {table.wind_e_mps.iloc[0]} m/s")
    # Over the turns the ground speed differs from TAS by up to the wind.
    check(worst["ground_minus_tas_mps"] > 15.0, f"wind: ground speed {worst}")


def check_unpaced_warning():
    """Issue 28: unpaced, the packets leave as fast as the flight is
    computed; above what a default receive buffer holds the run warns once
    on stderr, and not below or when paced."""
    scenario = os.path.join(SOURCE, "data", "scenarios", "appendix_e.json")

    def stderr_of(path, *extra):
        result = subprocess.run([APP, "run", path, "--out", os.path.join(WORK, "warned"),
                                 "--flightgear", "127.0.0.1:9", *extra],
                                capture_output=True, text=True)
        check(result.returncode == 0, f"unpaced: exit {result.returncode}: {result.stderr}")
        return result.stderr

    warned = stderr_of(scenario)
    check(warned.count("warning:") == 1 and "--realtime" in warned and "166" in warned
          and "801 packets" in warned, f"unpaced Appendix E (801 packets): {warned!r}")
    check("warning" not in stderr_of(scenario, "--realtime=1000"), "paced: a warning")
    document = json.load(open(scenario))
    document["output_rate_hz"] = 2
    slow = os.path.join(WORK, "two_hz.json")
    json.dump(document, open(slow, "w"))
    quiet = stderr_of(slow)  # 161 packets: a default buffer holds them
    check("warning" not in quiet, f"2 Hz output, 161 packets: {quiet!r}")


def check_pace(scenario, factor, label):
    extra = ["--realtime"] if factor == 1 else [f"--realtime={factor:g}"]
    packets, table = fly(scenario, os.path.join(WORK, label), *extra)
    expected_s = (table.t_s.iloc[-1] - table.t_s.iloc[0]) / factor
    arrivals = [t for t, _ in packets]
    span = arrivals[-1] - arrivals[0]
    intervals = [b - a for a, b in zip(arrivals, arrivals[1:])]
    sample_interval = statistics.median(table.t_s.diff().dropna()) / factor
    median = statistics.median(intervals)
    summary = json.load(open(os.path.join(WORK, label, "summary.json")))["realtime"]
    print(f"{label}: x{factor:g}, {len(packets)} packets over {span:.3f} s wall "
          f"(expected {expected_s:.3f} s), median interval {median * 1e3:.2f} ms "
          f"(expected {sample_interval * 1e3:.2f} ms); summary {summary}")
    check(len(packets) == len(table), f"{label}: {len(packets)} packets for {len(table)} rows")
    check(abs(span / expected_s - 1) < 0.05, f"{label}: wall span {span} s, expected {expected_s}")
    check(abs(median / sample_interval - 1) < 0.05,
          f"{label}: median interval {median} s, expected {sample_interval}")
    check(summary["factor"] == factor and summary["instants"] == len(table), f"summary {summary}")
    check(abs(summary["wall_time_s"] / expected_s - 1) < 0.05, f"summary wall {summary}")
    check(0.0 <= summary["mean_lag_s"] <= summary["max_lag_s"], f"summary lags {summary}")


def check_pacing():
    document = json.load(open(os.path.join(SOURCE, "data", "scenarios", "appendix_e.json")))
    document["manoeuvres"] = [dict(document["manoeuvres"][0], duration_s=5, delay_s=1,
                                   bank_duration_s=3)]
    five = os.path.join(WORK, "five_seconds.json")
    json.dump(document, open(five, "w"))
    check_pace(five, 1, "paced_x1")
    check_pace(os.path.join(SOURCE, "data", "scenarios", "appendix_e.json"), 16, "paced_x16")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    if PACING:
        check_pacing()
    else:
        check_appendix_e()
        check_wind()
        check_unpaced_warning()
    for failure in FAILURES[:20]:
        print("FAIL:", failure)
    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
