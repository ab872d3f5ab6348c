// libFuzzer target: a track or waypoint file's text (the report's
// four-column form or CSV) through the reader and its checks; the first
// byte picks the track kind and whether it is read as waypoints.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "f111/common/error.h"
#include "f111/track/track.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr f111::TrackKind kKinds[] = {f111::TrackKind::kCartesian,
                                        f111::TrackKind::kVelocityBankAltitude,
                                        f111::TrackKind::kVelocityBankNormalAccel};
  const f111::TrackKind kind = kKinds[data[0] % 3];
  const bool waypoints = (data[0] & 0x4) != 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (waypoints) {
      const f111::Track track = f111::parse_waypoints(text, "fuzz.dat", kind);
      (void)f111::track_from_waypoints(track, 10.0);
    } else {
      const f111::Track track = f111::parse_track(text, "fuzz.dat", kind);
      (void)f111::track_at(track, 0.5 * track.duration_s());
    }
  } catch (const f111::InputError&) {
  }
  return 0;
}
