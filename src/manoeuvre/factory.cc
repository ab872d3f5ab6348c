#include <fmt/format.h>

#include "f111/common/error.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/specs.h"

namespace f111 {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

std::unique_ptr<Manoeuvre> make_manoeuvre(const ManoeuvreSpec& spec) {
  const auto problems = check_spec(spec);
  if (!problems.empty()) {
    const SpecProblem& first = problems.front();
    throw InputError(InputErrorDetail{fmt::format("manoeuvre {}", manoeuvre_type_name(spec)),
                                      first.field, first.value, first.allowed, first.message});
  }
  return std::visit(
      Overloaded{
          [](const ThrottleStepSpec& s) { return make_throttle_step(s); },
          [](const AccelDecelSpec& s) { return make_accel_decel(s); },
          [](const PushOverPullUpSpec& s) { return make_pushover_pullup(s); },
          [](const PullUpSpec& s) { return make_pullup(s); },
          [](const LevelTurnSpec& s) { return make_level_turn(s); },
          [](const AlphaTurnSpec& s) { return make_alpha_turn(s); },
          [](const AltitudeChangeSpec& s) { return make_altitude_change(s); },
          [](const DiveClimbSpec& s) { return make_dive_climb(s); },
          [](const AltitudeChangeTurnSpec& s) { return make_altitude_change_turn(s); },
          [](const HookTurnSpec& s) { return make_hook_turn(s); },
          [](const GeneralSpec& s) { return make_general(s); },
      },
      spec);
}

}  // namespace f111
