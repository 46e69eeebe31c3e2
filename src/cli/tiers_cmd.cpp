// parkrl tiers: the tiers table from the outputs of tools/benchmark_tiers.sh
// (trainer/stats/tiers_table.h), printed and written to DIR/table.md.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "core/error.h"
#include "core/text_file.h"
#include "trainer/stats/tiers_table.h"

namespace parkrl {

CommandRun add_tiers_command(CLI::App& app) {
  auto o = std::make_shared<TiersTableOptions>();
  app.add_option("tiers", o->tiers, "tiers in table order (DIR/<tier>/...)")->required()->expected(1, -1);
  app.add_option("--dir", o->dir, "the benchmark's output folder")->required();
  app.add_option("--episodes", o->episodes, "episodes per tier and controller, as run")->capture_default_str();
  app.add_option("--seed", o->seed, "held-out seed, as run")->capture_default_str();
  app.add_option("--checkpoint", o->checkpoint, "the policy's run folder, as run");
  app.add_flag("--shot", o->shot, "the policy also ran with the shot (policy_shot/), as run");
  app.add_option("--planner-free", o->planner_free, "the planner-free policy's run folder (planner_free/), as run");
  app.add_option("--planner-free-flags", o->planner_free_flags, "the eval flags it ran with, as run");
  app.add_option("--max-steps", o->max_steps, "the built-in controllers' decision limit, as run")->capture_default_str();
  return [o] {
    if (!std::filesystem::is_directory(o->dir)) throw InputError("--dir: " + o->dir + ": not a folder");
    const std::string md = tiers_table_markdown(*o);
    write_text_file_atomic((std::filesystem::path(o->dir) / "table.md").string(), md);
    std::fputs(md.c_str(), stdout);
    return 0;
  };
}

}  // namespace parkrl
