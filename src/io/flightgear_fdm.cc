#include "f111/io/flightgear_fdm.h"

#include <fmt/format.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "f111/atmosphere/atmosphere.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/gearing.h"
#include "f111/fcs/pilot_inputs.h"

namespace f111 {
namespace {

// The F-111C's two TF30-P-103 turbofans share the lever.
constexpr std::uint32_t kEngines = 2;
constexpr std::uint32_t kEngineRunning = 2;
// JP-4's density, about 0.78 kg/l (MIL-DTL-5624), as lb per US gallon:
// FlightGear's fuel flow is in gallons per hour.
constexpr double kJp4_lb_per_usgal = 6.5;
// Full travel for the normalised surface positions: the deflections at
// full stick and pedal of the report's gearing (Appendix C, C2, C4/C7,
// C5/C8, C9).
constexpr double kElevatorFull_deg = kElevatorPerStick_deg;
constexpr double kRudderFull_deg = kRudderPerPedal_deg;
constexpr double kSpoilerFull_deg = kSpoilerDemandMax_deg;
// Subsonic calibrated airspeed from impact pressure (isentropic, γ = 1.4):
// CAS = a0 √(5 ((qc/p0 + 1)^(2/7) − 1)), a0 the sea-level sound speed.
constexpr double kGamma = AtmosphereConstants::kHeatCapacityRatio;
constexpr double kIsentropicExponent = kGamma / (kGamma - 1.0);

class BigEndianWriter {
 public:
  explicit BigEndianWriter(FgNetFdmPacket& packet) : packet_(packet) {}
  void u32(std::uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) {
      packet_[at_++] = static_cast<std::uint8_t>(value >> shift);
    }
  }
  void i32(std::int32_t value) { u32(std::bit_cast<std::uint32_t>(value)); }
  void f32(float value) { u32(std::bit_cast<std::uint32_t>(value)); }
  void f64(double value) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    u32(static_cast<std::uint32_t>(bits >> 32));
    u32(static_cast<std::uint32_t>(bits));
  }
  template <class T, std::size_t N>
  void all(const std::array<T, N>& values) {
    for (const T value : values) {
      if constexpr (std::is_same_v<T, float>) {
        f32(value);
      } else {
        u32(value);
      }
    }
  }
  std::size_t size() const { return at_; }

 private:
  FgNetFdmPacket& packet_;
  std::size_t at_ = 0;
};

void encode_motion(BigEndianWriter& w, const FgNetFdm& f) {
  w.f64(f.longitude_rad);
  w.f64(f.latitude_rad);
  w.f64(f.altitude_m);
  for (const float value :
       {f.agl_m,          f.phi_rad,      f.theta_rad,      f.psi_rad,        f.alpha_rad,
        f.beta_rad,       f.phidot_radps, f.thetadot_radps, f.psidot_radps,   f.vcas_kn,
        f.climb_rate_fps, f.v_north_fps,  f.v_east_fps,     f.v_down_fps,     f.v_body_u_fps,
        f.v_body_v_fps,   f.v_body_w_fps, f.a_x_pilot_fps2, f.a_y_pilot_fps2, f.a_z_pilot_fps2,
        f.stall_warning,  f.slip_deg}) {
    w.f32(value);
  }
}

void encode_systems(BigEndianWriter& w, const FgNetFdm& f) {
  w.u32(f.num_engines);
  w.all(f.eng_state);
  for (const auto* values : {&f.rpm, &f.fuel_flow_gph, &f.fuel_px_psi, &f.egt_degf, &f.cht_degf,
                             &f.mp_osi, &f.tit, &f.oil_temp_degf, &f.oil_px_psi}) {
    w.all(*values);
  }
  w.u32(f.num_tanks);
  w.all(f.fuel_quantity);
  w.u32(f.num_wheels);
  w.all(f.wow);
  w.all(f.gear_pos);
  w.all(f.gear_steer);
  w.all(f.gear_compression);
  w.u32(f.cur_time);
  w.i32(f.warp);
  w.f32(f.visibility_m);
  for (const float value :
       {f.elevator, f.elevator_trim_tab, f.left_flap, f.right_flap, f.left_aileron, f.right_aileron,
        f.rudder, f.nose_wheel, f.speedbrake, f.spoilers}) {
    w.f32(value);
  }
}

double calibrated_airspeed_mps(const AtmosphereSample& air, double mach) {
  const double p0 = AtmosphereConstants::kSeaLevelPressure_Pa;
  const double a0 = standard_atmosphere(0.0).sound_speed_mps;
  const double impact_Pa =
      air.pressure_Pa *
      (std::pow(1.0 + 0.5 * (kGamma - 1.0) * mach * mach, kIsentropicExponent) - 1.0);
  return a0 * std::sqrt(2.0 / (kGamma - 1.0) *
                        (std::pow(impact_Pa / p0 + 1.0, 1.0 / kIsentropicExponent) - 1.0));
}

float normalised(double deflection_rad, double full_deg) {
  return static_cast<float>(std::clamp(rad_to_deg(deflection_rad) / full_deg, -1.0, 1.0));
}

float fps(double mps) { return static_cast<float>(m_to_ft(mps)); }

void set_rates_and_velocities(const Sample& sample, const Eigen::Matrix3d& origin_to_local,
                              FgNetFdm& f) {
  const AirframeState& a = sample.state.airframe;
  const AirframeState& rates = sample.outputs.airframe.rates;
  // Euler angle rates from the body rates (the kinematics of eqs A14–A16).
  const double sf = std::sin(a.phi_rad);
  const double cf = std::cos(a.phi_rad);
  f.phidot_radps =
      static_cast<float>(a.p_radps + std::tan(a.theta_rad) * (a.q_radps * sf + a.r_radps * cf));
  f.thetadot_radps = static_cast<float>(a.q_radps * cf - a.r_radps * sf);
  f.psidot_radps = static_cast<float>((a.q_radps * sf + a.r_radps * cf) / std::cos(a.theta_rad));
  // Ground velocity: north-east-down at the origin, re-expressed at the
  // aircraft for FlightGear.
  const Eigen::Vector3d origin_ned(rates.xe_m, rates.ye_m, -rates.altitude_m);
  const Eigen::Vector3d ned = origin_to_local * origin_ned;
  f.v_north_fps = fps(ned.x());
  f.v_east_fps = fps(ned.y());
  f.v_down_fps = fps(ned.z());
  f.climb_rate_fps = fps(-ned.z());
  // The body-axis velocity is the one relative to the air (FlightGear's
  // uBody/vBody/wBody, JSBSim's AeroUVW, the v_wind_body_* of older
  // net_fdm.hxx): V (cos α cos β, sin β, sin α cos β), the states V, α, β
  // being air-relative (docs/environment.md). In wind it differs from the
  // ground velocity above by the wind.
  const double cb = std::cos(a.beta_rad);
  f.v_body_u_fps = fps(a.tas_mps * std::cos(a.alpha_rad) * cb);
  f.v_body_v_fps = fps(a.tas_mps * std::sin(a.beta_rad));
  f.v_body_w_fps = fps(a.tas_mps * std::sin(a.alpha_rad) * cb);
  f.a_y_pilot_fps2 = fps(sample.outputs.airframe.lateral_accel_g * kGravity_mps2);
  f.a_z_pilot_fps2 = fps(-sample.outputs.airframe.normal_accel_g * kGravity_mps2);
}

void set_systems(const Sample& sample, FgNetFdm& f) {
  f.num_engines = kEngines;
  const double per_engine_gph =
      sample.outputs.propulsion.fuel_flow_lbph / kEngines / kJp4_lb_per_usgal;
  for (std::uint32_t i = 0; i < kEngines; ++i) {
    f.eng_state[i] = kEngineRunning;
    f.fuel_flow_gph[i] = static_cast<float>(per_engine_gph);
  }
  const SurfaceDeflections& s = sample.outputs.surfaces;
  f.elevator = normalised(s.elevator_rad, kElevatorFull_deg);
  f.left_aileron = normalised(s.aileron_rad, aileron_demand_deg(kStickLatLimit));
  f.right_aileron = -f.left_aileron;
  f.rudder = normalised(s.rudder_rad, kRudderFull_deg);
  f.spoilers = normalised(s.spoiler_rad, kSpoilerFull_deg);
}

}  // namespace

FgNetFdmPacket encode(const FgNetFdm& fdm) {
  FgNetFdmPacket packet{};
  BigEndianWriter writer(packet);
  writer.u32(fdm.version);
  writer.u32(0);  // padding
  encode_motion(writer, fdm);
  encode_systems(writer, fdm);
  if (writer.size() != kFgNetFdmSize) {
    throw std::logic_error(fmt::format("FGNetFDM encoded to {} bytes", writer.size()));
  }
  return packet;
}

FgNetFdm fgnetfdm_from_sample(const Sample& sample, const LocalTangentPlane& plane,
                              double reference_time_s) {
  const AirframeState& a = sample.state.airframe;
  const GeodeticPose pose =
      plane.pose(a.xe_m, a.ye_m, a.altitude_m, {a.phi_rad, a.theta_rad, a.psi_rad});
  FgNetFdm f;
  f.longitude_rad = pose.position.longitude_rad;
  f.latitude_rad = pose.position.latitude_rad;
  f.altitude_m = pose.position.height_m;
  f.agl_m = static_cast<float>(a.altitude_m);
  f.phi_rad = static_cast<float>(pose.attitude.roll_rad);
  f.theta_rad = static_cast<float>(pose.attitude.pitch_rad);
  f.psi_rad = static_cast<float>(pose.attitude.yaw_rad);
  f.alpha_rad = static_cast<float>(a.alpha_rad);
  f.beta_rad = static_cast<float>(a.beta_rad);
  f.vcas_kn = static_cast<float>(
      mps_to_kn(calibrated_airspeed_mps(sample.outputs.air, sample.outputs.mach)));
  set_rates_and_velocities(sample, plane.origin_to_local_ned(pose.position), f);
  set_systems(sample, f);
  f.cur_time = static_cast<std::uint32_t>(std::floor(reference_time_s + sample.time_s));
  return f;
}

FlightGearStream::FlightGearStream(const std::string& host, int port, const GeodeticOrigin& origin,
                                   double reference_time_s)
    : sender_(host, port), plane_(origin.point()), reference_time_s_(reference_time_s) {}

void FlightGearStream::send(const Sample& sample) {
  const FgNetFdmPacket packet = encode(fgnetfdm_from_sample(sample, plane_, reference_time_s_));
  sender_.send(packet.data(), packet.size());
}

UdpSender::UdpSender(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  const int status = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
  if (status != 0 || found == nullptr) {
    throw InputError({"FlightGear output", "host", fmt::format("{}:{}", host, port),
                      "a host name or address that resolves, and a port 1 to 65535",
                      ::gai_strerror(status)});
  }
  socket_ = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
  const int error = errno;
  address_size_ = static_cast<unsigned>(std::min<std::size_t>(found->ai_addrlen, address_.size()));
  std::memcpy(address_.data(), found->ai_addr, address_size_);
  ::freeaddrinfo(found);
  if (socket_ < 0) {
    throw InputError({"FlightGear output", "socket", fmt::format("{}:{}", host, port),
                      "a UDP socket the system grants", std::strerror(error)});
  }
}

UdpSender::~UdpSender() {
  if (socket_ >= 0) {
    ::close(socket_);
  }
}

void UdpSender::send(const std::uint8_t* data, std::size_t size) {
  const ssize_t n = ::sendto(socket_, data, size, 0,
                             reinterpret_cast<const sockaddr*>(address_.data()), address_size_);
  if (n == static_cast<ssize_t>(size)) {
    ++sent_;
  } else {
    ++errors_;
  }
}

}  // namespace f111
