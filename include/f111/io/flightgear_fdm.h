#pragma once

// FlightGear's native flight-dynamics protocol (FGNetFDM, version 24, the
// layout of FlightGear's src/Network/net_fdm.hxx): one 408-byte UDP packet
// per output sample, network byte order (big-endian uint32, IEEE float
// and double), 4 engines, 3 wheels and 4 tanks at most. FlightGear run as
// `fgfs --native-fdm=socket,in,60,,PORT,udp --fdm=null` draws the aircraft
// where the packets put it (docs/visualisation.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "f111/geo/geodetic.h"
#include "f111/io/sample.h"

namespace f111 {

inline constexpr std::uint32_t kFgNetFdmVersion = 24;
inline constexpr std::size_t kFgNetFdmSize = 408;
inline constexpr int kFgMaxEngines = 4;
inline constexpr int kFgMaxWheels = 3;
inline constexpr int kFgMaxTanks = 4;
// What a receiver's default UDP buffer holds of these datagrams: Linux's
// net.core.rmem_default, 212 992 bytes, takes 166 of them (the kernel
// charges each 408-byte datagram about 1.28 kB; measured on loopback,
// docs/visualisation.md). A burst larger than this is lost in part unless
// the receiver reads as fast as the sender writes.
inline constexpr std::int64_t kFgDefaultReceiveBufferPackets = 166;
inline constexpr std::int64_t kFgDefaultReceiveBuffer_bytes = 212992;

// The packet's fields in FlightGear's units (its comments in net_fdm.hxx):
// radians, metres, feet per second, knots, US gallons per hour.
struct FgNetFdm {
  std::uint32_t version = kFgNetFdmVersion;
  double longitude_rad = 0.0;
  double latitude_rad = 0.0;
  double altitude_m = 0.0;  // above sea level
  float agl_m = 0.0F;
  float phi_rad = 0.0F;
  float theta_rad = 0.0F;
  float psi_rad = 0.0F;  // true heading
  float alpha_rad = 0.0F;
  float beta_rad = 0.0F;
  float phidot_radps = 0.0F;  // Euler angle rates
  float thetadot_radps = 0.0F;
  float psidot_radps = 0.0F;
  float vcas_kn = 0.0F;
  float climb_rate_fps = 0.0F;
  float v_north_fps = 0.0F;
  float v_east_fps = 0.0F;
  float v_down_fps = 0.0F;
  // Velocity relative to the air mass, body axes (FlightGear's get_uBody();
  // v_wind_body_* before version 24): |v_body| is the true airspeed.
  float v_body_u_fps = 0.0F;
  float v_body_v_fps = 0.0F;
  float v_body_w_fps = 0.0F;
  float a_x_pilot_fps2 = 0.0F;
  float a_y_pilot_fps2 = 0.0F;
  float a_z_pilot_fps2 = 0.0F;
  float stall_warning = 0.0F;
  float slip_deg = 0.0F;
  std::uint32_t num_engines = 0;
  std::array<std::uint32_t, kFgMaxEngines> eng_state{};  // 0 off, 1 cranking, 2 running
  std::array<float, kFgMaxEngines> rpm{};
  std::array<float, kFgMaxEngines> fuel_flow_gph{};
  std::array<float, kFgMaxEngines> fuel_px_psi{};
  std::array<float, kFgMaxEngines> egt_degf{};
  std::array<float, kFgMaxEngines> cht_degf{};
  std::array<float, kFgMaxEngines> mp_osi{};
  std::array<float, kFgMaxEngines> tit{};
  std::array<float, kFgMaxEngines> oil_temp_degf{};
  std::array<float, kFgMaxEngines> oil_px_psi{};
  std::uint32_t num_tanks = 0;
  std::array<float, kFgMaxTanks> fuel_quantity{};
  std::uint32_t num_wheels = 0;
  std::array<std::uint32_t, kFgMaxWheels> wow{};
  std::array<float, kFgMaxWheels> gear_pos{};
  std::array<float, kFgMaxWheels> gear_steer{};
  std::array<float, kFgMaxWheels> gear_compression{};
  std::uint32_t cur_time = 0;  // POSIX seconds
  std::int32_t warp = 0;
  float visibility_m = 0.0F;
  // Surface positions, normalised to ±1.
  float elevator = 0.0F;
  float elevator_trim_tab = 0.0F;
  float left_flap = 0.0F;
  float right_flap = 0.0F;
  float left_aileron = 0.0F;
  float right_aileron = 0.0F;
  float rudder = 0.0F;
  float nose_wheel = 0.0F;
  float speedbrake = 0.0F;
  float spoilers = 0.0F;
};

using FgNetFdmPacket = std::array<std::uint8_t, kFgNetFdmSize>;

// The packet in network byte order (the 4 bytes after the version are
// FlightGear's padding, zero).
FgNetFdmPacket encode(const FgNetFdm& fdm);

// A sample as FlightGear sees it: the pose on the Earth (geo/geodetic.h),
// the air data, velocities, body rates, surfaces and the two TF30s' fuel
// flow; fields the model has no counterpart for stay zero.
// `reference_time_s` is the POSIX time of t = 0 (cur_time).
FgNetFdm fgnetfdm_from_sample(const Sample& sample, const LocalTangentPlane& plane,
                              double reference_time_s);

// Sends packets to one UDP address. A send that fails (nobody listening,
// network down) is counted, not thrown: a viewer going away does not end
// the flight.
class UdpSender {
 public:
  // Throws InputError naming the host and port when the address cannot be
  // resolved or the socket not opened.
  UdpSender(const std::string& host, int port);
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  ~UdpSender();

  void send(const std::uint8_t* data, std::size_t size);
  long packets_sent() const { return sent_; }
  long send_errors() const { return errors_; }

 private:
  int socket_ = -1;
  std::array<std::uint8_t, 128> address_{};  // a sockaddr_storage's bytes
  unsigned address_size_ = 0;
  long sent_ = 0;
  long errors_ = 0;
};

// Samples to FlightGear: each sample's packet sent as it comes.
class FlightGearStream {
 public:
  // `reference_time_s`: POSIX time of t = 0. Throws InputError as UdpSender.
  FlightGearStream(const std::string& host, int port, const GeodeticOrigin& origin,
                   double reference_time_s);
  void send(const Sample& sample);
  const UdpSender& sender() const { return sender_; }

 private:
  UdpSender sender_;
  LocalTangentPlane plane_;
  double reference_time_s_;
};

}  // namespace f111
