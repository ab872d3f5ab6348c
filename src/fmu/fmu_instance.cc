#include "fmu_instance.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace f111::fmu {
namespace {

// The shortest text that reads back as the same double.
std::string number(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
  return std::string(text, end);
}

bool is_input(const Variable& v) { return v.causality == Causality::kInput; }

// The byte form of a saved state (fmi2SerializeFMUstate): a magic and
// format number, the phase, the settings, the experiment's times, and the
// flight's snapshot in the C API's byte form.
constexpr char kStateMagic[8] = {'F', '1', '1', '1', 'F', 'M', 'U', 'S'};
constexpr std::uint32_t kStateFormat = 1;

class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_bytes(const std::vector<char>& data) {
    put(static_cast<std::uint64_t>(data.size()));
    bytes.insert(bytes.end(), data.begin(), data.end());
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  Reader(const char* data, size_t size) : data_(data), size_(size) {}
  template <typename T>
  bool get(T& value) {
    if (size_ - at_ < sizeof(T)) return false;
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool get_bytes(std::vector<char>& out) {
    std::uint64_t n = 0;
    if (!get(n) || size_ - at_ < n) return false;
    out.assign(data_ + at_, data_ + at_ + n);
    at_ += static_cast<size_t>(n);
    return true;
  }
  bool at_end() const { return at_ == size_; }

 private:
  const char* data_;
  size_t size_;
  size_t at_ = 0;
};

}  // namespace

Instance::Instance(std::string name, const fmi2CallbackFunctions& callbacks, std::string data_dir,
                   bool logging_on)
    : name_(std::move(name)),
      logger_(callbacks.logger),
      environment_(callbacks.componentEnvironment),
      data_dir_(std::move(data_dir)),
      logging_on_(logging_on),
      settings_(start_settings()) {}

Settings Instance::start_settings() const {
  Settings s;
  for (const Variable& v : variables()) {
    if (v.causality == Causality::kParameter && v.type == Type::kReal) {
      s.parameters[v.slot] = v.start;
    }
  }
  s.database = kDefaultDatabase;
  return s;
}

void Instance::log(fmi2Status status, const char* category, const std::string& message) const {
  if (logger_ == nullptr) return;
  const bool always = status == fmi2Error || status == fmi2Fatal;
  const bool enabled = logging_on_ && (categories_.empty() || categories_.count(category) > 0);
  if (!always && !enabled) return;
  // The message goes as an argument, never as the format: it may hold '%'.
  logger_(environment_, name_.c_str(), status, category, "%s", message.c_str());
}

fmi2Status Instance::error(const std::string& message) {
  log(fmi2Error, "logStatusError", message);
  if (phase_ != Phase::kFatal) phase_ = Phase::kError;
  return fmi2Error;
}

bool Instance::allowed(const char* function, std::initializer_list<Phase> phases) {
  for (Phase p : phases) {
    if (p == phase_) return true;
  }
  static const char* const kNames[] = {
      "instantiated", "initialization mode", "step complete", "terminated", "error", "fatal"};
  error(std::string(function) + " is not allowed in the state \"" +
        kNames[static_cast<int>(phase_)] + "\" (FMI 2.0 §4.2.4)");
  return false;
}

fmi2Status Instance::set_debug_logging(bool on, size_t count, const fmi2String categories[]) {
  static const std::set<std::string> kKnown = {"logStatusError", "logStatusWarning",
                                               "logStatusDiscard", "logEvents", "logCalls"};
  std::set<std::string> chosen;
  for (size_t i = 0; i < count; ++i) {
    if (categories == nullptr || categories[i] == nullptr || kKnown.count(categories[i]) == 0) {
      return error(std::string("fmi2SetDebugLogging: unknown log category \"") +
                   (categories != nullptr && categories[i] != nullptr ? categories[i] : "(null)") +
                   "\"; the categories are logStatusError, logStatusWarning, logStatusDiscard, "
                   "logEvents, logCalls");
    }
    chosen.insert(categories[i]);
  }
  logging_on_ = on;
  categories_ = std::move(chosen);
  return fmi2OK;
}

fmi2Status Instance::setup_experiment(double start_time, bool stop_defined, double stop_time) {
  if (!allowed("fmi2SetupExperiment", {Phase::kInstantiated})) return fmi2Error;
  if (!std::isfinite(start_time) || (stop_defined && !(stop_time >= start_time))) {
    return error("fmi2SetupExperiment: startTime " + number(start_time) + ", stopTime " +
                 (stop_defined ? number(stop_time) : std::string("undefined")) +
                 ": need a finite start and a stop time not before it");
  }
  start_time_ = start_time;
  stop_time_defined_ = stop_defined;
  stop_time_ = stop_time;
  return fmi2OK;
}

fmi2Status Instance::enter_initialization() {
  if (!allowed("fmi2EnterInitializationMode", {Phase::kInstantiated})) return fmi2Error;
  phase_ = Phase::kInitialization;
  return fmi2OK;
}

fmi2Status Instance::exit_initialization() {
  if (!allowed("fmi2ExitInitializationMode", {Phase::kInitialization})) return fmi2Error;
  if (!ensure_flight()) return fmi2Error;
  phase_ = Phase::kStepComplete;
  return fmi2OK;
}

fmi2Status Instance::terminate() {
  if (!allowed("fmi2Terminate", {Phase::kStepComplete})) return fmi2Error;
  phase_ = Phase::kTerminated;
  return fmi2OK;
}

fmi2Status Instance::reset() {
  if (!allowed("fmi2Reset", {Phase::kInstantiated, Phase::kInitialization, Phase::kStepComplete,
                             Phase::kTerminated, Phase::kError})) {
    return fmi2Error;
  }
  // The database stays loaded (it is read-only and the same files).
  phase_ = Phase::kInstantiated;
  settings_ = start_settings();
  start_time_ = 0.0;
  stop_time_defined_ = false;
  stop_time_ = 0.0;
  ended_ = false;
  flight_.reset();
  trim_.reset();
  columns_.clear();
  flight_status_ = F111SIM_FLYING;
  log(fmi2OK, "logEvents", "reset to the start values");
  return fmi2OK;
}

bool Instance::condition(f111sim_trim_condition& c) {
  const auto& p = settings_.parameters;
  f111sim_trim_condition_init(&c);
  const double none = std::numeric_limits<double>::quiet_NaN();
  auto optional = [none](double value) { return value == 0.0 ? none : value; };
  if ((p[kMach] != 0.0) == (p[kTas] != 0.0)) {
    error("fmi2ExitInitializationMode: mach = " + number(p[kMach]) + ", tas_mps = " +
          number(p[kTas]) + ": exactly one of the two must be nonzero (the trim speed)");
    return false;
  }
  c.mass_kg = p[kMass];
  c.sweep_deg = p[kSweep];
  c.mach = optional(p[kMach]);
  c.tas_mps = optional(p[kTas]);
  c.altitude_ft = p[kAltitude];
  c.drag_index = p[kDragIndex];
  c.heading_deg = p[kHeading];
  c.turn_g = optional(p[kTurnG]);
  c.turn_rate_degps = optional(p[kTurnRate]);
  c.bank_deg = optional(p[kBank]);
  c.pullup_g = optional(p[kPullupG]);
  c.gamma_deg = p[kGamma];
  c.sideslip_deg = optional(p[kSideslip]);
  return true;
}

bool Instance::ensure_flight() {
  if (flight_ && trim_ && trimmed_for_.same_trim(settings_)) return true;
  if (!database_ || database_variant_ != settings_.database) {
    f111sim_database* loaded = nullptr;
    if (f111sim_database_load(data_dir_.c_str(), settings_.database.c_str(), &loaded) !=
        F111SIM_OK) {
      error(std::string("parameter database = \"") + settings_.database +
            "\": " + f111sim_last_error());
      return false;
    }
    database_.reset(loaded);
    database_variant_ = settings_.database;
  }
  f111sim_trim_condition c;
  if (!condition(c)) return false;
  f111sim_trim_result* trimmed = nullptr;
  const int result = f111sim_trim(database_.get(), &c, &trimmed);
  SharedTrim trim(trimmed, TrimFree{});
  if (result != F111SIM_OK) {
    error(std::string("the trim at the parameters failed: ") + f111sim_last_error());
    return false;
  }
  if (!start_flight(trim)) return false;
  f111sim_controls controls{};
  f111sim_trim_controls(trim.get(), &controls);
  const double trimmed_inputs[kInputCount] = {controls.stick_lon, controls.stick_lat,
                                              controls.pedal, controls.throttle};
  for (std::size_t i = 0; i < kInputCount; ++i) {
    if (!settings_.input_set[i]) settings_.inputs[i] = trimmed_inputs[i];
  }
  trimmed_for_ = settings_;
  log(fmi2OK, "logEvents", std::string("trimmed:\n") + f111sim_trim_report(trim.get()));
  return true;
}

bool Instance::start_flight(const SharedTrim& trim) {
  f111sim_flight_options options;
  f111sim_flight_options_init(&options);
  options.simulation_rate_hz = settings_.parameters[kSimulationRate];
  // The importer reads every step's outputs; the output rate only matters
  // to observers, which the FMU has none of, so it is the simulation rate.
  options.output_rate_hz = options.simulation_rate_hz;
  f111sim_flight* flight = nullptr;
  if (f111sim_flight_from_trim(trim.get(), &options, &flight) != F111SIM_OK) {
    error(std::string("parameter simulation_rate_hz = ") + number(options.simulation_rate_hz) +
          ": " + f111sim_last_error());
    return false;
  }
  flight_.reset(flight);
  trim_ = trim;
  f111sim_flight_dt(flight_.get(), &dt_s_);
  ended_ = false;
  refresh_outputs();
  return true;
}

void Instance::refresh_outputs() {
  columns_.resize(f111sim_column_count());
  f111sim_flight_columns(flight_.get(), columns_.data(), columns_.size());
  f111sim_flight_get_status(flight_.get(), &flight_status_);
}

fmi2Status Instance::get_real(const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  if (!allowed("fmi2GetReal",
               {Phase::kInitialization, Phase::kStepComplete, Phase::kTerminated, Phase::kError})) {
    return fmi2Error;
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = find_variable(vr[i], Type::kReal);
    if (v == nullptr) {
      return error("fmi2GetReal: value reference " + std::to_string(vr[i]) +
                   " is no Real variable of this FMU (modelDescription.xml lists them)");
    }
    const bool needs_flight =
        v->causality == Causality::kOutput || (is_input(*v) && !settings_.input_set[v->slot]);
    if (needs_flight && !flight_) {
      if (phase_ != Phase::kInitialization || !ensure_flight()) {
        return phase_ == Phase::kError
                   ? fmi2Error
                   : error("fmi2GetReal: " + v->name + " has no value before the trim");
      }
    }
    switch (v->causality) {
      case Causality::kParameter:
        value[i] = settings_.parameters[v->slot];
        break;
      case Causality::kInput:
        value[i] = settings_.inputs[v->slot];
        break;
      case Causality::kOutput:
        value[i] = columns_[v->slot];
        break;
    }
  }
  return fmi2OK;
}

fmi2Status Instance::get_integer(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  if (!allowed("fmi2GetInteger",
               {Phase::kInitialization, Phase::kStepComplete, Phase::kTerminated, Phase::kError})) {
    return fmi2Error;
  }
  for (size_t i = 0; i < n; ++i) {
    if (find_variable(vr[i], Type::kInteger) == nullptr) {
      return error("fmi2GetInteger: value reference " + std::to_string(vr[i]) +
                   " is no Integer variable (flight_status is " + std::to_string(kStatusReference) +
                   ")");
    }
    if (!flight_ && (phase_ != Phase::kInitialization || !ensure_flight())) {
      return phase_ == Phase::kError ? fmi2Error
                                     : error("fmi2GetInteger: flight_status before the trim");
    }
    value[i] = flight_status_;
  }
  return fmi2OK;
}

fmi2Status Instance::get_string(const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  if (!allowed("fmi2GetString",
               {Phase::kInitialization, Phase::kStepComplete, Phase::kTerminated, Phase::kError})) {
    return fmi2Error;
  }
  for (size_t i = 0; i < n; ++i) {
    if (find_variable(vr[i], Type::kString) == nullptr) {
      return error("fmi2GetString: value reference " + std::to_string(vr[i]) +
                   " is no String variable (database is " + std::to_string(kDatabaseReference) +
                   ")");
    }
    value[i] = settings_.database.c_str();
  }
  return fmi2OK;
}

fmi2Status Instance::set_real(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  if (!allowed("fmi2SetReal",
               {Phase::kInstantiated, Phase::kInitialization, Phase::kStepComplete})) {
    return fmi2Error;
  }
  // Checked whole before any value is taken, so a refused call changes
  // nothing.
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = find_variable(vr[i], Type::kReal);
    if (v == nullptr || v->causality == Causality::kOutput) {
      return error("fmi2SetReal: value reference " + std::to_string(vr[i]) +
                   (v == nullptr ? " is no Real variable of this FMU"
                                 : " is the output " + v->name + ", which cannot be set"));
    }
    if (v->causality == Causality::kParameter && phase_ == Phase::kStepComplete) {
      return error("fmi2SetReal: " + v->name +
                   " is a fixed parameter: it can be set only before "
                   "fmi2ExitInitializationMode (then fmi2Reset to change it)");
    }
    if (!std::isfinite(value[i])) {
      return error("fmi2SetReal: " + v->name + " = " + number(value[i]) +
                   ": must be a finite number");
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = find_variable(vr[i], Type::kReal);
    if (v->causality == Causality::kParameter) {
      settings_.parameters[v->slot] = value[i];
    } else {
      settings_.inputs[v->slot] = value[i];
      if (phase_ != Phase::kStepComplete) settings_.input_set[v->slot] = true;
    }
  }
  return fmi2OK;
}

fmi2Status Instance::set_string(const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  if (!allowed("fmi2SetString", {Phase::kInstantiated, Phase::kInitialization})) {
    return fmi2Error;
  }
  for (size_t i = 0; i < n; ++i) {
    if (find_variable(vr[i], Type::kString) == nullptr) {
      return error("fmi2SetString: value reference " + std::to_string(vr[i]) +
                   " is no String variable (database is " + std::to_string(kDatabaseReference) +
                   ")");
    }
    if (value[i] == nullptr || *value[i] == '\0') {
      return error(
          "fmi2SetString: database is empty or NULL; allowed: a variant in the FMU's "
          "resources/database/ (windtunnel, flighttest)");
    }
  }
  for (size_t i = 0; i < n; ++i) settings_.database = value[i];
  return fmi2OK;
}

fmi2Status Instance::refuse_values(const char* function, size_t n) {
  if (n == 0) return fmi2OK;
  return error(std::string(function) +
               ": this FMU has no variables of that type (modelDescription.xml lists them)");
}

fmi2Status Instance::do_step(double current_time, double step_size) {
  if (!allowed("fmi2DoStep", {Phase::kStepComplete})) return fmi2Error;
  double flight_time = 0.0;
  f111sim_flight_time(flight_.get(), &flight_time);
  const double now = start_time_ + flight_time;
  const double time_tolerance = 1e-9 * std::max(1.0, std::abs(now));
  if (!std::isfinite(current_time) || std::abs(current_time - now) > time_tolerance) {
    return error("fmi2DoStep: currentCommunicationPoint = " + number(current_time) +
                 " s, but the FMU is at " + number(now) +
                 " s; it steps only forward from where it is (restore an earlier time with "
                 "fmi2SetFMUstate)");
  }
  const double ratio = step_size / dt_s_;
  const double steps = std::round(ratio);
  if (!std::isfinite(step_size) || step_size <= 0.0 || steps < 1.0 ||
      std::abs(ratio - steps) > 1e-9 * ratio) {
    return error("fmi2DoStep: communicationStepSize = " + number(step_size) +
                 " s: must be a positive whole multiple of the simulation step " + number(dt_s_) +
                 " s (simulation_rate_hz = " + number(settings_.parameters[kSimulationRate]) + ")");
  }
  if (stop_time_defined_ && current_time + step_size > stop_time_ + time_tolerance) {
    return error("fmi2DoStep: the step to " + number(current_time + step_size) +
                 " s passes the stopTime " + number(stop_time_) + " s of fmi2SetupExperiment");
  }
  if (ended_) {
    log(fmi2Discard, "logStatusDiscard", "fmi2DoStep: the flight has ended; nothing to step");
    return fmi2Discard;
  }
  const f111sim_controls controls{settings_.inputs[kStickLon], settings_.inputs[kStickLat],
                                  settings_.inputs[kPedal], settings_.inputs[kThrottle]};
  int status = F111SIM_FLYING;
  if (f111sim_flight_step_pilot(flight_.get(), &controls, static_cast<int64_t>(steps), &status) !=
      F111SIM_OK) {
    return error(std::string("fmi2DoStep: ") + f111sim_last_error());
  }
  refresh_outputs();
  if (status != F111SIM_FLYING) {
    ended_ = true;
    log(fmi2Discard, "logStatusDiscard",
        std::string("fmi2DoStep: the flight ended: ") + f111sim_flight_failure(flight_.get()));
    return fmi2Discard;
  }
  return fmi2OK;
}

fmi2Status Instance::last_successful_time(fmi2Real* value) const {
  double flight_time = 0.0;
  if (flight_) f111sim_flight_time(flight_.get(), &flight_time);
  *value = start_time_ + flight_time;
  return fmi2OK;
}

fmi2Status Instance::terminated(fmi2Boolean* value) const {
  *value = ended_ ? fmi2True : fmi2False;
  return fmi2OK;
}

fmi2Status Instance::get_state(fmi2FMUstate* state) {
  if (!allowed("fmi2GetFMUstate", {Phase::kInstantiated, Phase::kInitialization,
                                   Phase::kStepComplete, Phase::kTerminated})) {
    return fmi2Error;
  }
  auto saved = std::make_unique<SavedState>();
  saved->phase = phase_;
  saved->settings = settings_;
  saved->start_time = start_time_;
  saved->stop_time = stop_time_;
  saved->stop_time_defined = stop_time_defined_;
  saved->ended = ended_;
  // A flight counts from the end of initialisation: before it, a restored
  // state trims again when it needs to.
  saved->has_flight =
      flight_ != nullptr && phase_ != Phase::kInstantiated && phase_ != Phase::kInitialization;
  if (saved->has_flight) {
    f111sim_snapshot* snapshot = nullptr;
    if (f111sim_flight_get_snapshot(flight_.get(), &snapshot) != F111SIM_OK) {
      return error(std::string("fmi2GetFMUstate: ") + f111sim_last_error());
    }
    saved->snapshot.reset(snapshot);
    saved->trim = trim_;
  }
  *state = saved.release();
  return fmi2OK;
}

fmi2Status Instance::set_state(const SavedState& state) {
  if (!allowed("fmi2SetFMUstate", {Phase::kInstantiated, Phase::kInitialization,
                                   Phase::kStepComplete, Phase::kTerminated, Phase::kError})) {
    return fmi2Error;
  }
  settings_ = state.settings;
  start_time_ = state.start_time;
  stop_time_ = state.stop_time;
  stop_time_defined_ = state.stop_time_defined;
  if (!state.has_flight) {
    flight_.reset();
    trim_.reset();
    columns_.clear();
    ended_ = false;
    phase_ = state.phase;
    return fmi2OK;
  }
  if (state.trim) {
    // A snapshot restores on a flight of the same model: the trim's.
    if (trim_ != state.trim || !flight_) {
      if (!start_flight(state.trim)) return fmi2Error;
      trimmed_for_ = state.settings;
    }
    if (f111sim_flight_set_snapshot(flight_.get(), state.snapshot.get()) != F111SIM_OK) {
      return error(std::string("fmi2SetFMUstate: ") + f111sim_last_error());
    }
  } else {
    // From bytes: trimmed again at the saved settings (bit for bit the
    // same trim), the flight restored from the snapshot's bytes.
    const Settings inputs_saved = settings_;
    flight_.reset();
    if (!ensure_flight()) return fmi2Error;
    settings_ = inputs_saved;
    f111sim_snapshot* snapshot = nullptr;
    if (f111sim_snapshot_deserialize(flight_.get(), state.snapshot_bytes.data(),
                                     state.snapshot_bytes.size(), &snapshot) != F111SIM_OK) {
      return error(std::string("fmi2SetFMUstate: ") + f111sim_last_error());
    }
    const SnapshotPointer owned(snapshot);
    if (f111sim_flight_set_snapshot(flight_.get(), owned.get()) != F111SIM_OK) {
      return error(std::string("fmi2SetFMUstate: ") + f111sim_last_error());
    }
  }
  ended_ = state.ended;
  refresh_outputs();
  phase_ = state.phase;
  log(fmi2OK, "logEvents", "FMU state restored");
  return fmi2OK;
}

std::vector<char> Instance::snapshot_bytes(const SavedState& state) {
  if (!state.has_flight) return {};
  if (!state.snapshot) return state.snapshot_bytes;
  size_t size = 0;
  f111sim_snapshot_serialize(state.snapshot.get(), nullptr, 0, &size);
  std::vector<char> bytes(size);
  if (f111sim_snapshot_serialize(state.snapshot.get(), bytes.data(), bytes.size(), &size) !=
      F111SIM_OK) {
    return {};
  }
  return bytes;
}

bool Instance::encode(const SavedState& state, std::vector<char>& out, const char* function) {
  const std::vector<char> flight = snapshot_bytes(state);
  if (state.has_flight && flight.empty()) {
    error(std::string(function) + ": " + f111sim_last_error());
    return false;
  }
  Writer w;
  for (char c : kStateMagic) w.put(c);
  w.put(kStateFormat);
  w.put(static_cast<std::int32_t>(state.phase));
  for (double p : state.settings.parameters) w.put(p);
  w.put_bytes(std::vector<char>(state.settings.database.begin(), state.settings.database.end()));
  for (double u : state.settings.inputs) w.put(u);
  for (bool set : state.settings.input_set) w.put(static_cast<std::uint8_t>(set));
  w.put(state.start_time);
  w.put(state.stop_time);
  w.put(static_cast<std::uint8_t>(state.stop_time_defined));
  w.put(static_cast<std::uint8_t>(state.ended));
  w.put(static_cast<std::uint8_t>(state.has_flight));
  w.put_bytes(flight);
  out = std::move(w.bytes);
  return true;
}

fmi2Status Instance::serialized_size(const SavedState& state, size_t* size) {
  std::vector<char> bytes;
  if (!encode(state, bytes, "fmi2SerializedFMUstateSize")) return fmi2Error;
  *size = bytes.size();
  return fmi2OK;
}

fmi2Status Instance::serialize(const SavedState& state, fmi2Byte out[], size_t size) {
  std::vector<char> bytes;
  if (!encode(state, bytes, "fmi2SerializeFMUstate")) return fmi2Error;
  if (size < bytes.size()) {
    return error("fmi2SerializeFMUstate: size = " + std::to_string(size) + ": the state needs " +
                 std::to_string(bytes.size()) + " bytes (fmi2SerializedFMUstateSize)");
  }
  std::memcpy(out, bytes.data(), bytes.size());
  return fmi2OK;
}

fmi2Status Instance::deserialize(const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  Reader r(bytes, size);
  auto saved = std::make_unique<SavedState>();
  bool ok = true;
  char magic[sizeof(kStateMagic)] = {};
  for (char& c : magic) ok = ok && r.get(c);
  std::uint32_t format = 0;
  std::int32_t phase = 0;
  ok = ok && std::memcmp(magic, kStateMagic, sizeof(magic)) == 0 && r.get(format) &&
       format == kStateFormat && r.get(phase) && phase >= 0 &&
       phase <= static_cast<std::int32_t>(Phase::kTerminated);
  for (double& p : saved->settings.parameters) ok = ok && r.get(p);
  std::vector<char> database;
  ok = ok && r.get_bytes(database);
  for (double& u : saved->settings.inputs) ok = ok && r.get(u);
  for (bool& set : saved->settings.input_set) {
    std::uint8_t flag = 0;
    ok = ok && r.get(flag);
    set = flag != 0;
  }
  std::uint8_t stop_defined = 0, ended = 0, has_flight = 0;
  ok = ok && r.get(saved->start_time) && r.get(saved->stop_time) && r.get(stop_defined) &&
       r.get(ended) && r.get(has_flight) && r.get_bytes(saved->snapshot_bytes) && r.at_end();
  if (!ok) {
    return error("fmi2DeSerializeFMUstate: " + std::to_string(size) +
                 " bytes are not an FMU state serialized by this FMU (format " +
                 std::to_string(kStateFormat) + ")");
  }
  saved->phase = static_cast<Phase>(phase);
  saved->settings.database.assign(database.begin(), database.end());
  saved->stop_time_defined = stop_defined != 0;
  saved->ended = ended != 0;
  saved->has_flight = has_flight != 0;
  *state = saved.release();
  return fmi2OK;
}

}  // namespace f111::fmu
