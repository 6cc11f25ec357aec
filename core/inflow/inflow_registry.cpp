// The inflow models by case-file name (inflow.model). Registering a new model: its factory's
// declaration and one row of the table.
#include <array>
#include <string>

#include "base/error.hpp"
#include "core/inflow/inflow_model.hpp"

namespace rotorcraft::inflow {

std::shared_ptr<const InflowModel> make_uniform_inflow(const InflowSettings&);
std::shared_ptr<const InflowModel> make_linear_inflow(const InflowSettings&);
std::shared_ptr<const InflowModel> make_prescribed_wake_inflow(const InflowSettings&);
std::shared_ptr<const InflowModel> make_free_wake_inflow(const InflowSettings&);

namespace {

struct Registration {
  const char* name;
  std::shared_ptr<const InflowModel> (*make)(const InflowSettings&);
};

constexpr std::array registry{
    Registration{"uniform", make_uniform_inflow},
    Registration{"linear", make_linear_inflow},
    Registration{"prescribed_wake", make_prescribed_wake_inflow},
    Registration{"free_wake", make_free_wake_inflow},
};

}  // namespace

std::shared_ptr<const InflowModel> make_inflow_model(std::string_view name,
                                                     const InflowSettings& settings) {
  for (const auto& r : registry)
    if (name == r.name) return r.make(settings);
  std::string allowed;
  for (const auto& r : registry) allowed += (allowed.empty() ? "" : ", ") + std::string(r.name);
  throw InputError("inflow.model", "'" + std::string(name) + "'", "expected one of: " + allowed);
}

std::vector<std::string> inflow_model_names() {
  std::vector<std::string> out;
  for (const auto& r : registry) out.emplace_back(r.name);
  return out;
}

}  // namespace rotorcraft::inflow
