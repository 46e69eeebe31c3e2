#include "trainer/widen_inputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "core/error.h"
#include "env/pose_history.h"

namespace parkrl {

namespace {

// The position of `back` in `steps`, or -1.
int entry_of(const std::vector<int>& steps, int back) {
  const auto it = std::find(steps.begin(), steps.end(), back);
  return it == steps.end() ? -1 : static_cast<int>(it - steps.begin());
}

void check_keeps_inputs(const EnvConfig& was, const EnvConfig& now, const std::string& where) {
  if (was.ray_velocities && !now.ray_velocities) {
    throw InputError(where + ": init_from observes env.ray_velocities, which this run's env drops");
  }
  for (int back : was.pose_history_steps) {
    if (entry_of(now.pose_history_steps, back) < 0) {
      throw InputError(where + ": init_from observes env.pose_history_steps entry " + std::to_string(back) +
                       ", which this run's env drops");
    }
  }
}

}  // namespace

bool widens_inputs(const EnvConfig& was, const EnvConfig& now, const std::string& where) {
  check_keeps_inputs(was, now, where);
  return now.ray_velocities != was.ray_velocities || now.pose_history_steps.size() != was.pose_history_steps.size();
}

std::vector<int> widened_input_columns(const EnvConfig& was, int was_size, const EnvConfig& now, int now_size,
                                       const std::string& where) {
  check_keeps_inputs(was, now, where);
  const int history_was = kPoseHistoryFeatures * static_cast<int>(was.pose_history_steps.size());
  const int history_now = kPoseHistoryFeatures * static_cast<int>(now.pose_history_steps.size());
  // What both observe in the same place: the layout's own inputs, and the
  // ray velocities when both have them.
  const int common = was_size - history_was;
  const int new_velocities = now_size - common - history_now;
  const bool sizes_add_up = common > 0 && (now.ray_velocities == was.ray_velocities ? new_velocities == 0 : new_velocities > 0);
  if (!sizes_add_up) {
    throw InputError(where + ": init_from's " + std::to_string(was_size) + " inputs do not widen to this run's " +
                     std::to_string(now_size) + " by its ray velocities and pose history");
  }
  std::vector<int> columns;
  columns.reserve(static_cast<size_t>(now_size));
  for (int i = 0; i < common; ++i) columns.push_back(i);
  columns.insert(columns.end(), static_cast<size_t>(new_velocities), -1);
  for (int back : now.pose_history_steps) {
    const int j = entry_of(was.pose_history_steps, back);
    for (int f = 0; f < kPoseHistoryFeatures; ++f) columns.push_back(j < 0 ? -1 : common + kPoseHistoryFeatures * j + f);
  }
  return columns;
}

namespace {

const Tensor& tensor_at(const TensorMap& t, const std::string& name, const std::string& where) {
  const auto it = t.find(name);
  if (it == t.end()) throw InputError(where + ": tensor '" + name + "' is missing (a PPO checkpoint has it)");
  return it->second;
}

// The [rows, old inputs] weight as [rows, columns.size()].
void widen_weight(TensorMap* t, const std::string& name, const std::vector<int>& columns, int was_inputs,
                  const std::string& where) {
  const Tensor& w = tensor_at(*t, name, where);
  if (w.shape.size() != 2 || w.shape[1] != was_inputs) {
    throw InputError(where + ": tensor '" + name + "' does not take the checkpoint's " + std::to_string(was_inputs) +
                     " inputs");
  }
  const int64_t rows = w.shape[0], now_inputs = static_cast<int64_t>(columns.size());
  const std::vector<float> old = w.as_f32();
  std::vector<float> wide(static_cast<size_t>(rows * now_inputs), 0.0f);
  for (int64_t r = 0; r < rows; ++r) {
    for (int64_t c = 0; c < now_inputs; ++c) {
      const int from = columns[static_cast<size_t>(c)];
      if (from >= 0) wide[static_cast<size_t>(r * now_inputs + c)] = old[static_cast<size_t>(r * was_inputs + from)];
    }
  }
  (*t)[name] = Tensor::f32({rows, now_inputs}, wide.data());
}

void widen_stats(TensorMap* t, const std::string& name, const std::vector<int>& columns, int was_inputs, double fill,
                 const std::string& where) {
  const std::vector<double> old = tensor_at(*t, name, where).as_f64();
  if (old.size() != static_cast<size_t>(was_inputs)) {
    throw InputError(where + ": tensor '" + name + "' does not hold the checkpoint's " + std::to_string(was_inputs) +
                     " inputs");
  }
  std::vector<double> wide(columns.size(), fill);
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] >= 0) wide[c] = old[static_cast<size_t>(columns[c])];
  }
  (*t)[name] = Tensor::f64({static_cast<int64_t>(wide.size())}, wide.data());
}

}  // namespace

void widen_ppo_inputs(const std::vector<int>& columns, TensorMap* tensors, std::string* agent_state_json,
                      const std::string& where) {
  const Tensor& actor_in = tensor_at(*tensors, "actor.0.weight", where);
  const Tensor& critic_in = tensor_at(*tensors, "critic.0.weight", where);
  if (actor_in.shape.size() != 2 || critic_in.shape.size() != 2) {
    throw InputError(where + ": the first layers' weights are not matrices");
  }
  const int was_inputs = static_cast<int>(actor_in.shape[1]);
  // Every column read must be one of the checkpoint's inputs: its state's
  // observation_size, from which the columns were mapped, could disagree
  // with its tensors.
  for (int from : columns) {
    if (from >= was_inputs) {
      throw InputError(where + ": observation_size does not match tensor 'actor.0.weight', which takes " +
                       std::to_string(was_inputs) + " inputs");
    }
  }
  const int64_t added = static_cast<int64_t>(columns.size()) - was_inputs;
  const int64_t hidden = actor_in.shape[0] + critic_in.shape[0];
  widen_weight(tensors, "actor.0.weight", columns, was_inputs, where);
  widen_weight(tensors, "critic.0.weight", columns, was_inputs, where);
  widen_stats(tensors, "obs_stats.mean", columns, was_inputs, 0.0, where);
  widen_stats(tensors, "obs_stats.var", columns, was_inputs, 1.0, where);
  const int64_t params = tensor_at(*tensors, "adam.m", where).elements() + added * hidden;
  const std::vector<float> zeros(static_cast<size_t>(params), 0.0f);
  (*tensors)["adam.m"] = Tensor::f32({params}, zeros.data());
  (*tensors)["adam.v"] = Tensor::f32({params}, zeros.data());
  nlohmann::json state = nlohmann::json::parse(*agent_state_json);
  state["adam_t"] = 0;
  *agent_state_json = state.dump();
}

}  // namespace parkrl
