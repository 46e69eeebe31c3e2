#include "trainer/train_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/text_file.h"
#include "env/replan_teacher.h"
#include "scenario/vehicle_presets.h"
#include "scenario/yaml_reader.h"

namespace parkrl {

const char* to_string(Algo a) { return a == Algo::kPpo ? "ppo" : "sac"; }
const char* to_string(ImitationTeacher t) {
  switch (t) {
    case ImitationTeacher::kAuto: return "auto";
    case ImitationTeacher::kReplan: return "replan";
    case ImitationTeacher::kStandstill: return "standstill";
  }
  return "?";
}
const char* to_string(Schedule::Kind k) { return k == Schedule::Kind::kConstant ? "constant" : "linear"; }
const char* to_string(Activation a) {
  return a == Activation::kTanh ? "tanh" : (a == Activation::kRelu ? "relu" : "swish");
}

namespace {

// The run file's bounds (docs/input_limits.md, "Run files"): each count
// bounds the work or memory it asks for; each rate, fraction and scale the
// range in which it means something. `positive`: the lower bound itself is
// refused (a learning rate of 0 learns nothing).
void bounded(MapReader& r, const std::string& key, double value, double lo, double hi, bool positive = false) {
  if (positive && value == lo) {
    check(false, r, key, "must be above " + yaml_number(lo) + " (docs/input_limits.md), found " + yaml_number(value));
  }
  check_within(r, key, value, lo, hi);
}

// A whole number read as a double (seeds and step counts beyond int), within [lo, hi].
int64_t whole(MapReader& r, const std::string& key, double value, double lo, double hi) {
  check_within(r, key, value, lo, hi);
  check(value == std::trunc(value), r, key, "must be a whole number, found " + yaml_number(value));
  return static_cast<int64_t>(value);
}

std::string resolve(const std::string& file, const std::string& rel) {
  if (rel.empty() || std::filesystem::path(rel).is_absolute()) return rel;
  return (std::filesystem::path(file).parent_path() / rel).lexically_normal().string();
}

// A value with a schedule: `key`, `key_schedule` (constant | linear) and,
// for linear, `key_end` (default 0; ML-Agents decays epsilon to 0.1). A run
// file's block is read over its hyperparameters file's, so a linear end
// read before stays unless this block sets it.
void scheduled(MapReader& r, const std::string& key, Schedule& s) {
  const bool was_linear = s.kind == Schedule::Kind::kLinear;
  r.number(key, s.start);
  r.choice(key + "_schedule", s.kind, {Schedule::Kind::kConstant, Schedule::Kind::kLinear});
  double end = was_linear ? s.end : 0.0;
  const bool has_end = r.has(key + "_end");
  r.number(key + "_end", end);
  check(!has_end || s.kind == Schedule::Kind::kLinear, r, key + "_end", "needs " + key + "_schedule: linear");
  s.end = s.kind == Schedule::Kind::kConstant ? s.start : end;
}

void read_ppo(MapReader& r, TrainConfig* cfg) {
  PpoConfig& p = cfg->ppo;
  r.integer("buffer_size", cfg->ppo_buffer_size);
  r.integer("minibatch_size", p.minibatch_size);
  r.integer("epochs", p.epochs);
  scheduled(r, "learning_rate", p.learning_rate);
  scheduled(r, "clip", p.clip);
  scheduled(r, "entropy_coef", p.entropy_coef);
  r.number("gamma", p.gamma);
  r.number("gae_lambda", p.gae_lambda);
  r.number("value_coef", p.value_coef);
  r.boolean("clip_value", p.clip_value);
  r.number("max_grad_norm", p.max_grad_norm);
  r.integer("hidden_units", p.hidden_units);
  r.integer("hidden_layers", p.hidden_layers);
  r.choice("activation", p.activation, {Activation::kTanh, Activation::kRelu, Activation::kSwish});
  r.choice("init", p.init, {PpoInit::kCleanRl, PpoInit::kMlAgents});
  r.number("action_clip", p.action_clip);
  r.choice("advantage_normalization", p.advantage_normalization,
           {AdvantageNormalization::kMinibatch, AdvantageNormalization::kBuffer});
  r.choice("entropy_over_actions", p.entropy_over_actions, {EntropyOverActions::kSum, EntropyOverActions::kMean});
  r.choice("normalizer_update", p.normalizer_update, {NormalizerUpdate::kStep, NormalizerUpdate::kRollout});
  r.choice("actor_head", p.actor_head, {ActorHead::kGaussian, ActorHead::kGear});
  r.boolean("normalize_observations", p.normalize_observations);
  r.number("observation_clip", p.observation_clip);
  r.boolean("scale_rewards", p.scale_rewards);
  r.number("reward_clip", p.reward_clip);
  r.number("init_log_std", p.init_log_std);
  r.number("adam_eps", p.adam_eps);
  bounded(r, "buffer_size", cfg->ppo_buffer_size, 1, 1000000);
  check(p.minibatch_size >= 1 && p.minibatch_size <= cfg->ppo_buffer_size, r, "minibatch_size",
        "must be in [1, buffer_size]");
  bounded(r, "epochs", p.epochs, 1, 1000);
  check(p.gamma > 0.0 && p.gamma <= 1.0, r, "gamma", "must be in (0, 1]");
  check(p.gae_lambda >= 0.0 && p.gae_lambda <= 1.0, r, "gae_lambda", "must be in [0, 1]");
  bounded(r, "learning_rate", p.learning_rate.start, 0.0, 1.0, true);
  bounded(r, "learning_rate_end", p.learning_rate.end, 0.0, 1.0);
  bounded(r, "clip", p.clip.start, 0.0, 10.0, true);
  bounded(r, "clip_end", p.clip.end, 0.0, 10.0);
  bounded(r, "entropy_coef", p.entropy_coef.start, 0.0, 1.0);
  bounded(r, "entropy_coef_end", p.entropy_coef.end, 0.0, 1.0);
  bounded(r, "value_coef", p.value_coef, 0.0, 1000.0);
  bounded(r, "max_grad_norm", p.max_grad_norm, 0.0, 1e6);  // 0: no clipping
  check(p.action_clip > 0.0 && p.action_clip <= 10.0, r, "action_clip", "must be in (0, 10]");
  bounded(r, "observation_clip", p.observation_clip, 0.0, 1e6, true);
  bounded(r, "reward_clip", p.reward_clip, 0.0, 1e6, true);
  bounded(r, "init_log_std", p.init_log_std, -10.0, 2.0);
  bounded(r, "adam_eps", p.adam_eps, 0.0, 1.0, true);
  bounded(r, "hidden_units", p.hidden_units, 1, 4096);
  bounded(r, "hidden_layers", p.hidden_layers, 0, 16);
}

void read_sac(MapReader& r, SacConfig& s) {
  r.number("learning_rate", s.learning_rate);
  r.integer("batch_size", s.batch_size);
  r.integer("buffer_size", s.buffer_size);
  r.integer("learning_starts", s.learning_starts);
  r.number("tau", s.tau);
  r.number("gamma", s.gamma);
  r.number("steps_per_update", s.steps_per_update);
  r.number("init_alpha", s.init_alpha);
  r.boolean("autotune_alpha", s.autotune_alpha);
  r.integer("hidden_units", s.hidden_units);
  r.integer("hidden_layers", s.hidden_layers);
  r.boolean("normalize_observations", s.normalize_observations);
  r.number("observation_clip", s.observation_clip);
  r.number("reward_scale", s.reward_scale);
  r.number("log_std_min", s.log_std_min);
  r.number("log_std_max", s.log_std_max);
  bounded(r, "learning_rate", s.learning_rate, 0.0, 1.0, true);
  bounded(r, "buffer_size", s.buffer_size, 1, 10000000);
  check(s.batch_size >= 1 && s.batch_size <= s.buffer_size, r, "batch_size", "must be in [1, buffer_size]");
  bounded(r, "batch_size", s.batch_size, 1, 1000000);
  bounded(r, "learning_starts", s.learning_starts, 0, 10000000);
  check(s.tau > 0.0 && s.tau <= 1.0, r, "tau", "must be in (0, 1]");
  check(s.gamma > 0.0 && s.gamma <= 1.0, r, "gamma", "must be in (0, 1]");
  bounded(r, "steps_per_update", s.steps_per_update, 0.0, 1000.0, true);
  bounded(r, "init_alpha", s.init_alpha, 0.0, 1000.0, true);
  bounded(r, "hidden_units", s.hidden_units, 1, 4096);
  bounded(r, "hidden_layers", s.hidden_layers, 0, 16);
  bounded(r, "observation_clip", s.observation_clip, 0.0, 1e6, true);
  bounded(r, "reward_scale", s.reward_scale, 0.0, 1e6, true);
  bounded(r, "log_std_min", s.log_std_min, -20.0, 5.0);
  bounded(r, "log_std_max", s.log_std_max, -20.0, 5.0);
  check(s.log_std_min < s.log_std_max, r, "log_std_min", "must be below log_std_max");
}

// env.guide: the route guide's replans, budget and clearances.
void read_guide(MapReader& w, GuideConfig& g) {
  w.integer("max_replans", g.max_replans);
  w.integer("max_expansions", g.max_expansions);
  w.number("margin_m", g.margin_m);
  w.number("slot_margin_m", g.slot_margin_m);
  check(g.margin_m >= 0.0 && g.margin_m <= 1.0, w, "margin_m", "must be in [0, 1]");
  check(g.slot_margin_m >= 0.0 && g.slot_margin_m <= g.margin_m, w, "slot_margin_m",
        "must be in [0, margin_m]");
  bounded(w, "max_replans", g.max_replans, 0, 1000);
  bounded(w, "max_expansions", g.max_expansions, 1, 10000000);
}

// env.rewards: every weight within +-1e6, the shaping's discount in [0, 1].
void read_rewards(MapReader& w, RewardConfig& c) {
  w.number("success", c.success);
  w.number("collision", c.collision);
  w.number("living", c.living);
  w.number("dpr_alpha_per_m", c.dpr_alpha_per_m);
  w.number("dpr_beta", c.dpr_beta);
  w.number("mar_zeta", c.mar_zeta);
  w.number("pose_success", c.pose_success);
  w.number("pose_collision", c.pose_collision);
  w.number("pose_time_cost", c.pose_time_cost);
  w.number("pose_shaping_scale", c.pose_shaping_scale);
  w.number("pose_heading_weight_per_rad", c.pose_heading_weight_per_rad);
  w.number("pose_inside_weight", c.pose_inside_weight);
  w.number("pose_speed_weight_per_m_s", c.pose_speed_weight_per_m_s);
  w.number("pose_shaping_gamma", c.pose_shaping_gamma);
  w.number("pose_standing_cost", c.pose_standing_cost);
  const std::pair<const char*, double> weights[] = {
      {"success", c.success}, {"collision", c.collision}, {"living", c.living},
      {"dpr_alpha_per_m", c.dpr_alpha_per_m}, {"dpr_beta", c.dpr_beta}, {"mar_zeta", c.mar_zeta},
      {"pose_success", c.pose_success}, {"pose_collision", c.pose_collision}, {"pose_time_cost", c.pose_time_cost},
      {"pose_shaping_scale", c.pose_shaping_scale}, {"pose_heading_weight_per_rad", c.pose_heading_weight_per_rad},
      {"pose_inside_weight", c.pose_inside_weight}, {"pose_speed_weight_per_m_s", c.pose_speed_weight_per_m_s},
      {"pose_standing_cost", c.pose_standing_cost}};
  for (const auto& [key, value] : weights) bounded(w, key, value, -1e6, 1e6);
  bounded(w, "pose_shaping_gamma", c.pose_shaping_gamma, 0.0, 1.0);
}

// env.sim: the physics step and its substeps.
void read_sim(MapReader& s, SimConfig& sim) {
  s.number("step_s", sim.step_s);
  s.integer("substeps", sim.substeps);
  check(sim.step_s > 0.0 && sim.step_s <= 0.1, s, "step_s", "must be in (0, 0.1]");
  bounded(s, "substeps", sim.substeps, 1, 1000);
}

// env.parking: the strict criterion's thresholds.
void read_parking(MapReader& p, ParkingCriteria& c) {
  p.number("min_inside_fraction", c.min_inside_fraction);
  p.number("max_heading_error_deg", c.max_heading_error_deg);
  p.number("max_speed_m_s", c.max_speed_m_s);
  p.number("trigger_size_m", c.trigger_size_m);
  bounded(p, "min_inside_fraction", c.min_inside_fraction, 0.0, 1.0, true);
  bounded(p, "max_heading_error_deg", c.max_heading_error_deg, 0.0, 180.0, true);
  bounded(p, "max_speed_m_s", c.max_speed_m_s, 0.0, 50.0);
  bounded(p, "trigger_size_m", c.trigger_size_m, 0.0, 10.0, true);
}

// env.action_mask: the speed cap from the sensed rays (env/action_mask.h).
void read_action_mask(MapReader& m, ActionMaskConfig& c) {
  m.boolean("enabled", c.enabled);
  m.number("margin_m", c.margin_m);
  m.number("brake_m_s2", c.brake_m_s2);
  m.number("horizon_m", c.horizon_m);
  m.number("step_m", c.step_m);
  m.boolean("redirect", c.redirect);
  m.number("min_travel_m", c.min_travel_m);
  m.integer("arcs", c.arcs);
  m.number("redirect_speed_m_s", c.redirect_speed_m_s);
  m.number("slot_margin_m", c.slot_margin_m);
  m.number("slot_within_m", c.slot_within_m);
  m.boolean("slot_margin_parallel_only", c.slot_margin_parallel_only);
  m.number("speed_margin_s", c.speed_margin_s);
  m.number("slot_speed_margin_s", c.slot_speed_margin_s);
  m.boolean("lot_bounds", c.lot_bounds);
  bounded(m, "min_travel_m", c.min_travel_m, 0.0, 10.0);
  bounded(m, "arcs", c.arcs, 1, 1001);
  bounded(m, "redirect_speed_m_s", c.redirect_speed_m_s, 0.0, 50.0, true);
  bounded(m, "margin_m", c.margin_m, 0.0, 2.0);
  if (!(c.slot_margin_m < 0.0)) bounded(m, "slot_margin_m", c.slot_margin_m, 0.0, 2.0);
  bounded(m, "slot_within_m", c.slot_within_m, 0.0, 50.0);
  bounded(m, "speed_margin_s", c.speed_margin_s, 0.0, 2.0);
  if (!(c.slot_speed_margin_s < 0.0)) bounded(m, "slot_speed_margin_s", c.slot_speed_margin_s, 0.0, 2.0);
  bounded(m, "brake_m_s2", c.brake_m_s2, 0.0, 100.0, true);
  bounded(m, "horizon_m", c.horizon_m, 0.0, 50.0, true);
  bounded(m, "step_m", c.step_m, 0.001, 1.0);
  // Each sample checks every ray's hit: a decision's cost.
  check(c.horizon_m / c.step_m <= 10000.0, m, "horizon_m", "over step_m must be at most 10,000 samples, found " +
                                                                yaml_number(c.horizon_m / c.step_m));
}

void read_env(MapReader& r, EnvConfig& e) {
  r.choice("control", e.control, {ControlMode::kRarlap, ControlMode::kFull});
  r.choice("observation", e.observation, {ObservationKind::kRarlap, ObservationKind::kEgo, ObservationKind::kGuided, ObservationKind::kSlot});
  r.choice("reward", e.reward, {RewardKind::kGor, RewardKind::kDpr, RewardKind::kMar, RewardKind::kPose});
  r.number("control_period_s", e.control_period_s);
  r.integer("max_steps", e.max_steps);
  r.number("rarlap_speed_m_s", e.rarlap_speed_m_s);
  r.number("rarlap_steer_step_rad", e.rarlap_steer_step_rad);
  r.number("ray_collision_m", e.ray_collision_m);
  r.boolean("rarlap_observe_heading", e.rarlap_observe_heading);
  r.boolean("ray_velocities", e.ray_velocities);
  std::vector<double> history;
  r.numbers("pose_history_steps", history);
  check(history.size() <= kMaxPoseHistoryEntries, r, "pose_history_steps",
        "must have at most " + std::to_string(kMaxPoseHistoryEntries) + " entries (docs/input_limits.md), found " +
            std::to_string(history.size()));
  e.pose_history_steps.clear();
  for (double back : history) {
    const int64_t decisions = whole(r, "pose_history_steps", back, 1, kMaxPoseHistoryDecisions);
    check(e.pose_history_steps.empty() || decisions > e.pose_history_steps.back(), r, "pose_history_steps",
          "must increase (decisions back, each once), found " + yaml_number(back) + " after " +
              std::to_string(e.pose_history_steps.empty() ? 0 : e.pose_history_steps.back()));
    e.pose_history_steps.push_back(static_cast<int>(decisions));
  }
  r.boolean("map_slot_edge", e.map_slot_edge);
  r.boolean("map_lot_bounds", e.map_lot_bounds);
  r.boolean("map_lot_bounds_at_parallel", e.map_lot_bounds_at_parallel);
  r.number("map_lot_bounds_within_m", e.map_lot_bounds_within_m);
  check(e.map_lot_bounds_within_m >= 0.0, r, "map_lot_bounds_within_m", "must be >= 0 (metres from the target slot)");
  r.choice("steer_input", e.steer_input, {SteerInput::kAngle, SteerInput::kRate});
  r.choice("speed_input", e.speed_input, {SpeedInput::kSpeed, SpeedInput::kAccel});
  r.number("full_max_speed_m_s", e.full_max_speed_m_s);
  r.number("full_max_reverse_m_s", e.full_max_reverse_m_s);
  r.number("full_max_accel_m_s2", e.full_max_accel_m_s2);
  r.number("full_stop_deadband", e.full_stop_deadband);
  r.number("max_target_distance_m", e.max_target_distance_m);
  r.number("standstill_m_s", e.standstill_m_s);
  check(e.standstill_m_s > 0.0 && e.standstill_m_s <= 1.0, r, "standstill_m_s", "must be in (0, 1]");
  r.text("vehicle", e.vehicle);
  r.text("sensor", e.sensor);
  r.map("guide", [&](MapReader& w) { read_guide(w, e.guide); });
  r.map("action_mask", [&](MapReader& m) { read_action_mask(m, e.action_mask); });
  r.map("rewards", [&](MapReader& w) { read_rewards(w, e.rewards); });
  r.map("sim", [&](MapReader& s) { read_sim(s, e.sim); });
  r.map("parking", [&](MapReader& p) { read_parking(p, e.sim.parking); });
  bounded(r, "max_steps", e.max_steps, 1, kMaxEpisodeSteps);
  bounded(r, "control_period_s", e.control_period_s, 0.0, 1.0, true);
  // Checked here, where the values are, not when the first env is built.
  const double physics_steps = e.control_period_s / e.sim.step_s;
  check(std::abs(physics_steps - std::round(physics_steps)) <= 1e-9, r, "control_period_s",
        "must be a whole multiple of sim.step_s (" + yaml_number(e.sim.step_s) + "), found " +
            yaml_number(e.control_period_s));
  if (!e.vehicle.empty()) vehicle_preset(e.vehicle, r.file(), r.line_of("vehicle"), r.full_key("vehicle"));
  if (!e.sensor.empty()) check_sensor_preset(e.sensor, r.file(), r.line_of("sensor"), r.full_key("sensor"));
  bounded(r, "rarlap_speed_m_s", e.rarlap_speed_m_s, 0.0, 50.0, true);
  bounded(r, "rarlap_steer_step_rad", e.rarlap_steer_step_rad, 0.0, 1.0, true);
  bounded(r, "ray_collision_m", e.ray_collision_m, -1.0, 10.0);  // below 0: off
  bounded(r, "full_max_speed_m_s", e.full_max_speed_m_s, 0.0, 50.0, true);
  bounded(r, "full_max_reverse_m_s", e.full_max_reverse_m_s, 0.0, 50.0, true);
  bounded(r, "full_max_accel_m_s2", e.full_max_accel_m_s2, 0.0, 100.0, true);
  bounded(r, "full_stop_deadband", e.full_stop_deadband, 0.0, 0.9);
  bounded(r, "max_target_distance_m", e.max_target_distance_m, 0.0, 10000.0, true);
}

}  // namespace

void read_env_config(const std::string& text, const std::string& file, EnvConfig* env) {
  const YAML::Node node = parse_yaml(text, file);
  if (node.IsNull()) return;
  MapReader r(node, file, "env");
  read_env(r, *env);
  r.finish();
}

void read_hyperparameters(const std::string& text, const std::string& file, TrainConfig* cfg) {
  MapReader r(parse_yaml(text, file), file, "");
  r.map("ppo", [&](MapReader& p) { read_ppo(p, cfg); });
  r.map("sac", [&](MapReader& s) { read_sac(s, cfg->sac); });
  r.finish();
}

// imitation: the teacher, the counts of demonstrations, epochs and DAgger
// rounds within their bounds; a PPO policy in the full control mode.
void read_imitation(MapReader& m, Algo algo, ControlMode control, ImitationConfig& c) {
  m.choice("teacher", c.teacher, {ImitationTeacher::kAuto, ImitationTeacher::kReplan, ImitationTeacher::kStandstill});
  m.integer("replan_every", c.replan_every);
  m.integer("lanes", c.lanes);
  m.integer("demo_episodes", c.demo_episodes);
  m.integer("epochs", c.epochs);
  m.integer("dagger_rounds", c.dagger_rounds);
  m.integer("dagger_episodes", c.dagger_episodes);
  m.integer("dagger_epochs", c.dagger_epochs);
  m.number("first_round_beta", c.first_round_beta);
  m.number("learning_rate", c.learning_rate);
  m.number("log_std_after", c.log_std_after);
  m.integer("critic_warmup_steps", c.critic_warmup_steps);
  bounded(m, "demo_episodes", c.demo_episodes, 0, kMaxDemoEpisodes);  // 0: no imitation
  check(c.replan_every >= 1 && c.replan_every <= kMaxReplanEvery, m, "replan_every",
        "must be in [1, " + std::to_string(kMaxReplanEvery) + "]");
  check(c.lanes >= 1 && c.lanes <= kMaxImitationLanes, m, "lanes",
        "must be in [1, " + std::to_string(kMaxImitationLanes) + "]");
  bounded(m, "epochs", c.epochs, 1, kMaxImitationEpochs);
  bounded(m, "dagger_rounds", c.dagger_rounds, 0, kMaxDaggerRounds);
  bounded(m, "dagger_episodes", c.dagger_episodes, 1, kMaxDaggerEpisodes);
  bounded(m, "dagger_epochs", c.dagger_epochs, 1, kMaxImitationEpochs);
  check(c.first_round_beta >= 0.0 && c.first_round_beta <= 1.0, m, "first_round_beta", "must be in [0, 1]");
  bounded(m, "learning_rate", c.learning_rate, 0.0, 1.0, true);
  check(c.log_std_after >= -5.0 && c.log_std_after <= 1.0, m, "log_std_after", "must be in [-5, 1]");
  bounded(m, "critic_warmup_steps", c.critic_warmup_steps, 0, 100000000);
  check(c.demo_episodes == 0 || algo == Algo::kPpo, m, "demo_episodes", "imitation trains a PPO policy (algo: ppo)");
  check(c.demo_episodes == 0 || control == ControlMode::kFull, m, "demo_episodes",
        "the experts drive the full control mode (env.control: full)");
}

TrainConfig parse_train_config(const std::string& text, const std::string& file) {
  MapReader r(parse_yaml(text, file), file, "");
  TrainConfig cfg;
  cfg.file = file;
  r.text("name", cfg.name);
  r.choice("algo", cfg.algo, {Algo::kPpo, Algo::kSac});
  if (r.has("hyperparameters")) {
    std::string rel;
    r.text("hyperparameters", rel);
    const std::string path = resolve(file, rel);
    read_hyperparameters(read_text_file(path), path, &cfg);
  }
  r.map("ppo", [&](MapReader& p) { read_ppo(p, &cfg); });
  r.map("sac", [&](MapReader& s) { read_sac(s, cfg.sac); });
  r.map("env", [&](MapReader& e) { read_env(e, cfg.env); });
  cfg.ppo.gear_stand_below = cfg.env.full_stop_deadband;
  check(cfg.ppo.actor_head != ActorHead::kGear ||
            (cfg.algo == Algo::kPpo && cfg.env.control == ControlMode::kFull && cfg.env.speed_input == SpeedInput::kSpeed &&
             cfg.ppo.action_clip == 1.0),
        r, "ppo", "actor_head: gear drives PPO's full control with speed_input: speed and action_clip: 1");
  r.map("imitation", [&](MapReader& m) { read_imitation(m, cfg.algo, cfg.env.control, cfg.imitation); });
  // `reward:` at the top overrides env.reward (what `parkrl train --reward` writes).
  r.choice("reward", cfg.env.reward, {RewardKind::kGor, RewardKind::kDpr, RewardKind::kMar, RewardKind::kPose});
  r.text("scenario", cfg.scenario_file);
  r.text("curriculum", cfg.curriculum_file);
  cfg.scenario_file = resolve(file, cfg.scenario_file);
  cfg.curriculum_file = resolve(file, cfg.curriculum_file);
  r.text("init_from", cfg.init_from);
  cfg.init_from = resolve(file, cfg.init_from);
  check(cfg.init_from.empty() || !cfg.imitation.enabled(), r, "init_from",
        "starts from a trained checkpoint: it excludes imitation (imitation.demo_episodes)");
  r.number("init_from_log_std", cfg.init_from_log_std);
  if (!std::isnan(cfg.init_from_log_std)) {
    check(!cfg.init_from.empty() && cfg.algo == Algo::kPpo, r, "init_from_log_std", "needs init_from and algo: ppo");
    bounded(r, "init_from_log_std", cfg.init_from_log_std, -5.0, 1.0);
  }
  r.integer("envs", cfg.envs);
  r.integer("threads", cfg.threads);
  double seed = 1.0, total = static_cast<double>(cfg.total_steps), every = static_cast<double>(cfg.checkpoint_every_steps),
         log = static_cast<double>(cfg.log_every_steps);
  r.number("seed", seed);
  r.number("total_steps", total);
  r.number("checkpoint_every_steps", every);
  r.number("log_every_steps", log);
  r.integer("stats_window_episodes", cfg.stats_window_episodes);
  // Whole and within bounds before the casts (a cast beyond the range is undefined).
  cfg.seed = static_cast<uint64_t>(whole(r, "seed", seed, 0, static_cast<double>(kMaxSeed)));
  cfg.total_steps = whole(r, "total_steps", total, 1, static_cast<double>(kMaxTotalSteps));
  cfg.checkpoint_every_steps = whole(r, "checkpoint_every_steps", every, 1, 1e12);
  cfg.log_every_steps = whole(r, "log_every_steps", log, 1, 1e12);
  bounded(r, "stats_window_episodes", cfg.stats_window_episodes, 1, 100000);
  check(cfg.scenario_file.empty() != cfg.curriculum_file.empty(), r, "scenario",
        "give exactly one of 'scenario' and 'curriculum'");
  bounded(r, "envs", cfg.envs, 1, kMaxEnvs);
  bounded(r, "threads", cfg.threads, 0, kMaxThreads);  // 0: one per core
  check(cfg.algo != Algo::kPpo || cfg.ppo_buffer_size % cfg.envs == 0, r, "envs",
        "must divide ppo.buffer_size (" + std::to_string(cfg.ppo_buffer_size) + ")");
  cfg.ppo.rollout_steps = cfg.ppo_buffer_size / cfg.envs;
  r.finish();
  return cfg;
}

TrainConfig load_train_config(const std::string& path) { return parse_train_config(read_text_file(path), path); }

}  // namespace parkrl
