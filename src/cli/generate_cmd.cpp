// parkrl generate: scenarios as JSON, a manifest, optional previews and
// SUMO exports, written into a staged folder that appears whole.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "core/error.h"
#include "env/held_out_seeds.h"
#include "plan/checked_generator.h"
#include "render/birdseye.h"
#include "render/montage.h"
#include "scenario/generator.h"
#include "scenario/scenario_export.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"

namespace parkrl {

namespace {

struct GenerateConfig {
  std::string scenario_file;
  int count = 16;
  uint64_t seed = 7;
  std::string out_dir = "runs/generated";
  bool export_sumo = false;
  bool preview = false;
  bool overwrite = false;
};

int run_generate(const GenerateConfig& cfg) {
  namespace fs = std::filesystem;
  const ScenarioSpec spec = load_scenario_spec(cfg.scenario_file);
  const auto generator_ptr = make_generator(spec, cfg.seed);
  const ScenarioGenerator& generator = *generator_ptr;
  StagedDir out(cfg.out_dir, cfg.overwrite);
  nlohmann::ordered_json manifest;
  manifest["format"] = "parkrl.manifest.v1";
  manifest["scenario_file"] = cfg.scenario_file;
  manifest["spec_name"] = spec.name;
  manifest["lot"] = generator.lot().name;
  manifest["seed"] = cfg.seed;
  manifest["count"] = cfg.count;
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  std::vector<Image> previews;
  const auto t0 = std::chrono::steady_clock::now();
  int last_percent = -1;
  for (int i = 0; i < cfg.count; ++i) {
    const Scenario sc = generator.generate(generated_scenario_seed(cfg.seed, i));
    char stem[32];
    std::snprintf(stem, sizeof stem, "scenario_%04d", i);
    write_text(out.path() / (std::string(stem) + ".json"), scenario_to_json(sc));
    nlohmann::ordered_json entry{{"file", std::string(stem) + ".json"}, {"seed", sc.seed}, {"target", sc.slots[sc.target.slot].id}};
    if (cfg.export_sumo) {
      const fs::path dir = out.path() / (std::string(stem) + "_sumo");
      fs::create_directory(dir);
      export_scenario_to_sumo(sc, dir.string(), stem);
      entry["sumo"] = std::string(stem) + "_sumo/" + stem + ".sumocfg";
    }
    if (cfg.preview) {
      Image img = draw_scenario(sc, BirdseyeStyle{}, std::string(stem) + "  target " + sc.slots[sc.target.slot].id);
      write_png(img, (out.path() / (std::string(stem) + ".png")).string());
      entry["preview"] = std::string(stem) + ".png";
      if (previews.size() < 64) previews.push_back(std::move(img));
    }
    entries.push_back(entry);
    const int percent = (i + 1) * 100 / cfg.count;
    if (cfg.count >= 100 && percent / 10 != last_percent / 10) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "generate: " << (i + 1) << "/" << cfg.count << " (" << percent << "%), " << static_cast<int>((i + 1) / std::max(s, 1e-9))
                << " scenarios/s\n";
      last_percent = percent;
    }
  }
  manifest["scenarios"] = entries;
  if (!previews.empty()) {
    std::vector<MontageCell> cells;
    for (const Image& p : previews) cells.push_back({&p, std::nullopt});
    write_png(montage(cells, 4, 360), (out.path() / "montage.png").string());
    manifest["montage"] = "montage.png";
  }
  write_text(out.path() / "manifest.json", manifest.dump(1) + "\n");
  out.commit();
  if (spec.feasibility.require_path) {
    const long rejected = generator.rejected_by_check();
    std::cout << "generate: the planner rejected " << rejected << " of " << rejected + generator.accepted()
              << " drawn scenarios as unsolvable\n";
  }
  std::cout << "generate: wrote " << cfg.count << " scenarios of lot '" << generator.lot().name << "' to " << cfg.out_dir << "\n";
  return 0;
}

}  // namespace

CommandRun add_generate_command(CLI::App& app) {
  auto cfg = std::make_shared<GenerateConfig>();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML)")->required();
  app.add_option("--count", cfg->count, "number of scenarios")->capture_default_str();
  app.add_option("--seed", cfg->seed, "run seed")->capture_default_str();
  app.add_option("--out", cfg->out_dir, "output folder (must not exist)")->capture_default_str();
  app.add_flag("--export-sumo", cfg->export_sumo, "also write each scenario as SUMO files");
  app.add_flag("--preview", cfg->preview, "draw a bird's-eye PNG of each scenario and a montage");
  app.add_flag("--overwrite", cfg->overwrite, "replace an existing output folder");
  app.parse_complete_callback([cfg] { require_flag_in("--count", cfg->count, 1, kMaxGeneratedScenarios); });
  return [cfg] { return run_generate(*cfg); };
}

}  // namespace parkrl
