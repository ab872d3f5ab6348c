// The C API's tables (states, all.csv columns) and snapshots, in memory
// and as bytes.

#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "c_api_internal.h"
#include "f111/aircraft/state_vector.h"
#include "f111/io/sample.h"

namespace f111::c_api {
namespace {

// NUL-terminated copies of the names, built once (the tables are constant;
// the C side needs C strings).
const std::vector<std::string>& column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Column& column : all_columns()) out.emplace_back(column.name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& state_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < kAircraftStateCount; ++i) out.emplace_back(state_name(i));
    return out;
  }();
  return names;
}

// The byte form of a snapshot: a header (magic, format version, a
// byte-order mark, the number of doubles), then the 53 states in the
// report's order, the four controls and the time, each an IEEE double in
// the writer's byte order. A reader on another byte order refuses it.
constexpr char kMagic[8] = {'F', '1', '1', '1', 'S', 'N', 'A', 'P'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kByteOrderMark = 0x01020304;
constexpr std::size_t kControlCount = 4;
constexpr std::size_t kDoubleCount = kAircraftStateCount + kControlCount + 1;
constexpr std::size_t kHeaderSize = sizeof(kMagic) + 3 * sizeof(std::uint32_t);
constexpr std::size_t kSerializedSize = kHeaderSize + kDoubleCount * sizeof(double);

std::vector<double> plain_values(const f111sim_snapshot::Plain& plain) {
  const AircraftStateVector state = pack(plain.state);
  std::vector<double> values(state.data(), state.data() + state.size());
  values.insert(values.end(), {plain.inputs.stick_lon, plain.inputs.stick_lat, plain.inputs.pedal,
                               plain.inputs.throttle_lever, plain.time_s});
  return values;
}

f111sim_snapshot::Plain plain_from(const double* values) {
  AircraftStateVector state;
  for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
    state(static_cast<Eigen::Index>(i)) = values[i];
  }
  f111sim_snapshot::Plain plain;
  plain.state = unpack(state);
  const double* controls = values + kAircraftStateCount;
  plain.inputs.stick_lon = controls[0];
  plain.inputs.stick_lat = controls[1];
  plain.inputs.pedal = controls[2];
  plain.inputs.throttle_lever = controls[3];
  plain.time_s = controls[kControlCount];
  return plain;
}

// A flight whose whole state is its aircraft, controls and time: no
// manoeuvre or hold with controller states inside (holds that wait for the
// next automatic step carry none), still air, flying.
bool plain_expressible(const f111sim_flight& f) {
  const Flight& flight = *f.flight;
  return !f.manoeuvre_commanded && !f.sequence_active && flight.holds_at_rest() &&
         flight.air_mass().still() && flight.status() == FlightStatus::kFlying;
}

std::string not_serializable_reason(const f111sim_snapshot& s) {
  (void)s;
  return "f111sim_snapshot_serialize: the snapshot holds a manoeuvre, a scenario sequence, an "
         "axis hold, air-mass state or a failure; only a flight at rest or under the pilot's "
         "controls (f111sim_flight_step_pilot), with held controls in still air, can be written "
         "as bytes (keep the snapshot in memory instead)";
}

}  // namespace
}  // namespace f111::c_api

using f111::c_api::fail;
using f111::c_api::guarded;
using f111::c_api::require;

extern "C" {

size_t f111sim_state_count(void) { return f111::kAircraftStateCount; }

const char* f111sim_state_name(size_t index) {
  try {
    const auto& names = f111::c_api::state_names();
    return index < names.size() ? names[index].c_str() : nullptr;
  } catch (...) {
    return nullptr;
  }
}

int f111sim_flight_state(const f111sim_flight* flight, double* values, size_t count) {
  return guarded("f111sim_flight_state", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_state", "flight");
    require(values, "f111sim_flight_state", "values");
    if (count < f111::kAircraftStateCount) {
      fail(F111SIM_ERROR_BUFFER_TOO_SMALL,
           "f111sim_flight_state: count = " + std::to_string(count) + ": needs at least " +
               std::to_string(f111::kAircraftStateCount));
    }
    const f111::AircraftStateVector state = f111::pack(f.flight->state());
    std::memcpy(values, state.data(), sizeof(double) * f111::kAircraftStateCount);
    return F111SIM_OK;
  });
}

size_t f111sim_column_count(void) { return f111::all_columns().size(); }

const char* f111sim_column_name(size_t index) {
  try {
    const auto& names = f111::c_api::column_names();
    return index < names.size() ? names[index].c_str() : nullptr;
  } catch (...) {
    return nullptr;
  }
}

int f111sim_column_index(const char* name, size_t* index) {
  return guarded("f111sim_column_index", [&] {
    require(name, "f111sim_column_index", "name");
    size_t& result = require(index, "f111sim_column_index", "index");
    const auto& names = f111::c_api::column_names();
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) {
        result = i;
        return F111SIM_OK;
      }
    }
    fail(F111SIM_ERROR_INVALID_ARGUMENT, std::string("f111sim_column_index: \"") + name +
                                             "\" is not an all.csv column (there are " +
                                             std::to_string(names.size()) +
                                             ", f111sim_column_name lists them)");
  });
}

int f111sim_flight_column(const f111sim_flight* flight, size_t index, double* value) {
  return guarded("f111sim_flight_column", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_column", "flight");
    double& result = require(value, "f111sim_flight_column", "value");
    const auto columns = f111::all_columns();
    if (index >= columns.size()) {
      fail(F111SIM_ERROR_INVALID_ARGUMENT,
           "f111sim_flight_column: index = " + std::to_string(index) + ": allowed 0 to " +
               std::to_string(columns.size() - 1));
    }
    result = columns[index].value(f.flight->sample());
    return F111SIM_OK;
  });
}

int f111sim_flight_column_by_name(const f111sim_flight* flight, const char* name, double* value) {
  return guarded("f111sim_flight_column_by_name", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_column_by_name", "flight");
    require(name, "f111sim_flight_column_by_name", "name");
    double& result = require(value, "f111sim_flight_column_by_name", "value");
    size_t index = 0;
    if (f111sim_column_index(name, &index) != F111SIM_OK) {
      fail(F111SIM_ERROR_INVALID_ARGUMENT,
           std::string("f111sim_flight_column_by_name: ") + f111sim_last_error());
    }
    result = f111::all_columns()[index].value(f.flight->sample());
    return F111SIM_OK;
  });
}

int f111sim_flight_columns(const f111sim_flight* flight, double* values, size_t count) {
  return guarded("f111sim_flight_columns", [&] {
    const f111sim_flight& f = require(flight, "f111sim_flight_columns", "flight");
    require(values, "f111sim_flight_columns", "values");
    const size_t needed = f111::all_columns().size();
    if (count < needed) {
      fail(F111SIM_ERROR_BUFFER_TOO_SMALL,
           "f111sim_flight_columns: count = " + std::to_string(count) + ": needs at least " +
               std::to_string(needed));
    }
    f111::column_values(f.flight->sample(), std::span<double>(values, needed));
    return F111SIM_OK;
  });
}

int f111sim_flight_get_snapshot(const f111sim_flight* flight, f111sim_snapshot** out) {
  return guarded("f111sim_flight_get_snapshot", [&] {
    require(out, "f111sim_flight_get_snapshot", "out");
    *out = nullptr;
    const f111sim_flight& f = require(flight, "f111sim_flight_get_snapshot", "flight");
    auto snapshot = std::make_unique<f111sim_snapshot>();
    snapshot->full = f.flight->get_state();
    if (f111::c_api::plain_expressible(f)) {
      snapshot->plain =
          f111sim_snapshot::Plain{f.flight->state(), f.flight->inputs(), f.flight->time_s()};
    }
    snapshot->next_in_sequence = f.next_in_sequence;
    snapshot->sequence_active = f.sequence_active;
    snapshot->completed = f.completed;
    snapshot->manoeuvre_commanded = f.manoeuvre_commanded;
    *out = snapshot.release();
    return F111SIM_OK;
  });
}

int f111sim_flight_set_snapshot(f111sim_flight* flight, const f111sim_snapshot* snapshot) {
  return guarded("f111sim_flight_set_snapshot", [&] {
    f111sim_flight& f = require(flight, "f111sim_flight_set_snapshot", "flight");
    const f111sim_snapshot& s = require(snapshot, "f111sim_flight_set_snapshot", "snapshot");
    if (s.sequence_active && s.next_in_sequence > f.sequence.size()) {
      fail(F111SIM_ERROR_INVALID_ARGUMENT,
           "f111sim_flight_set_snapshot: the snapshot is of a scenario flight with more "
           "manoeuvres than this flight's");
    }
    if (s.full) {
      f.flight->set_state(*s.full);
    } else {
      f.flight->reset(s.plain->state, s.plain->inputs, s.plain->time_s);
    }
    f.next_in_sequence = s.next_in_sequence;
    f.sequence_active = s.sequence_active;
    f.completed = s.completed;
    f.manoeuvre_commanded = s.manoeuvre_commanded;
    return F111SIM_OK;
  });
}

void f111sim_snapshot_free(f111sim_snapshot* snapshot) { delete snapshot; }

int f111sim_snapshot_time(const f111sim_snapshot* snapshot, double* time_s) {
  return guarded("f111sim_snapshot_time", [&] {
    const f111sim_snapshot& s = require(snapshot, "f111sim_snapshot_time", "snapshot");
    require(time_s, "f111sim_snapshot_time", "time_s") =
        s.full ? s.full->time_s() : s.plain->time_s;
    return F111SIM_OK;
  });
}

int f111sim_snapshot_serialize(const f111sim_snapshot* snapshot, void* buffer, size_t capacity,
                               size_t* size) {
  return guarded("f111sim_snapshot_serialize", [&] {
    const f111sim_snapshot& s = require(snapshot, "f111sim_snapshot_serialize", "snapshot");
    require(size, "f111sim_snapshot_serialize", "size") = f111::c_api::kSerializedSize;
    if (!s.plain) fail(F111SIM_ERROR_UNSUPPORTED, f111::c_api::not_serializable_reason(s));
    if (buffer == nullptr) return F111SIM_OK;
    if (capacity < f111::c_api::kSerializedSize) {
      fail(F111SIM_ERROR_BUFFER_TOO_SMALL,
           "f111sim_snapshot_serialize: capacity = " + std::to_string(capacity) + ": needs " +
               std::to_string(f111::c_api::kSerializedSize) + " bytes");
    }
    auto* out = static_cast<unsigned char*>(buffer);
    const std::uint32_t header[3] = {f111::c_api::kFormatVersion, f111::c_api::kByteOrderMark,
                                     static_cast<std::uint32_t>(f111::c_api::kDoubleCount)};
    std::memcpy(out, f111::c_api::kMagic, sizeof(f111::c_api::kMagic));
    std::memcpy(out + sizeof(f111::c_api::kMagic), header, sizeof(header));
    const std::vector<double> values = f111::c_api::plain_values(*s.plain);
    std::memcpy(out + f111::c_api::kHeaderSize, values.data(), values.size() * sizeof(double));
    return F111SIM_OK;
  });
}

int f111sim_snapshot_deserialize(const f111sim_flight* flight, const void* buffer, size_t size,
                                 f111sim_snapshot** out) {
  return guarded("f111sim_snapshot_deserialize", [&] {
    require(out, "f111sim_snapshot_deserialize", "out");
    *out = nullptr;
    require(flight, "f111sim_snapshot_deserialize", "flight");
    if (buffer == nullptr) {
      fail(F111SIM_ERROR_INVALID_ARGUMENT, "f111sim_snapshot_deserialize: buffer is NULL");
    }
    const auto* in = static_cast<const unsigned char*>(buffer);
    std::uint32_t header[3] = {0, 0, 0};
    if (size == f111::c_api::kSerializedSize) {
      std::memcpy(header, in + sizeof(f111::c_api::kMagic), sizeof(header));
    }
    if (size != f111::c_api::kSerializedSize ||
        std::memcmp(in, f111::c_api::kMagic, sizeof(f111::c_api::kMagic)) != 0 ||
        header[0] != f111::c_api::kFormatVersion || header[1] != f111::c_api::kByteOrderMark ||
        header[2] != f111::c_api::kDoubleCount) {
      fail(F111SIM_ERROR_INPUT,
           "f111sim_snapshot_deserialize: " + std::to_string(size) +
               " bytes: not a snapshot written by f111sim_snapshot_serialize (format " +
               std::to_string(f111::c_api::kFormatVersion) + ", " +
               std::to_string(f111::c_api::kSerializedSize) + " bytes, this byte order)");
    }
    std::vector<double> values(f111::c_api::kDoubleCount);
    std::memcpy(values.data(), in + f111::c_api::kHeaderSize, values.size() * sizeof(double));
    for (double value : values) {
      if (!std::isfinite(value)) {
        fail(F111SIM_ERROR_INPUT,
             "f111sim_snapshot_deserialize: the bytes hold a value that is "
             "not a finite number");
      }
    }
    auto snapshot = std::make_unique<f111sim_snapshot>();
    snapshot->plain = f111::c_api::plain_from(values.data());
    *out = snapshot.release();
    return F111SIM_OK;
  });
}

}  // extern "C"
