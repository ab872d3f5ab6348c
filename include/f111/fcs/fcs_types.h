#pragma once

// Value types of the flight control system (Appendix C).
//
// The FCS states keep the report's numbering (x15..x51, Tables C2–C5) and
// the report's internal scaling (degree-based signals: e.g. the pitch stick
// lag output 2*x15 is in deg/s). They are abstract filter states; their
// scaling is documented in docs/state_map.md. Everything that crosses the
// FCS boundary (sensors in, surfaces out) is SI and radians.

namespace f111 {

// Pilot (or manoeuvre controller) inputs u1..u4 (Table C1).
struct PilotInputs {
  double throttle_lever = 1.0;  // u1, after the throttle profile, 1..15
  double stick_lon = 0.0;       // u2, -1 (full aft) .. 0.64 (full forward)
  double stick_lat = 0.0;       // u3, -1 .. 1, positive = left
  double pedal = 0.0;           // u4, -1 .. 1, positive = left
};

// Aircraft motion the FCS senses, from the airframe derivative evaluation
// of the same instant (C20, C35–C39).
struct FcsSensors {
  double tas_mps = 0.0;
  double alpha_rad = 0.0;
  double alpha_dot_radps = 0.0;
  double beta_dot_radps = 0.0;
  double p_radps = 0.0;
  double q_radps = 0.0;
  double r_radps = 0.0;
  double p_dot_radps2 = 0.0;
  double q_dot_radps2 = 0.0;
  double r_dot_radps2 = 0.0;
  double phi_rad = 0.0;
  double theta_rad = 0.0;
};

// Control surface positions (D1–D4), radians.
struct SurfaceDeflections {
  double elevator_rad = 0.0;
  double aileron_rad = 0.0;
  double rudder_rad = 0.0;
  double spoiler_rad = 0.0;
};

// FCS and engine states in the report's numbering. x41, x42 and x46 are
// the 300 rad/s structural filters the report drops (§2.2.3); they do not
// exist here.
struct FcsState {
  // Pitch command augmentation (C10–C24).
  double x15 = 0.0;                                   // stick lag
  double x16 = 0.0, x17 = 0.0, x18 = 0.0, x19 = 0.0;  // structural notch
  double x20 = 0.0, x21 = 0.0;                        // pitch damper servo
  double x22 = 0.0, x23 = 0.0;                        // series trim actuator
  double x24 = 0.0;                                   // elevator actuator, delta_e = 20 x24 (deg)
  double x25 = 0.0, x26 = 0.0, x27 = 0.0, x28 = 0.0;  // inverse model
  // Roll command augmentation (C25–C37).
  double x29 = 0.0;                                   // lateral stick lag
  double x30 = 0.0, x31 = 0.0, x32 = 0.0, x33 = 0.0;  // structural notch
  double x34 = 0.0, x35 = 0.0;                        // roll damper servo
  double x36 = 0.0;                                   // aileron actuator, delta_a = 20 x36 (deg)
  double x37 = 0.0, x38 = 0.0, x39 = 0.0;             // inverse model
  // Yaw damper (C38–C45).
  double x40 = 0.0;                        // yaw-rate washout
  double x43 = 0.0, x44 = 0.0, x45 = 0.0;  // lateral-acceleration network
  double x47 = 0.0, x48 = 0.0;             // yaw damper servo
  double x49 = 0.0;                        // rudder actuator, delta_r = 20 x49 (deg)
  double x50 = 0.0;                        // spoiler actuator, delta_s = 20 x50 (deg)
  // Engine (C46).
  double x51 = 1.0;  // lagged throttle, throttle units 1..15
};

}  // namespace f111
