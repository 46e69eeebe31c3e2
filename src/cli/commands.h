// The parkrl subcommands. Each registers its flags on a CLI11 app and
// returns the function that runs it (thin mains, one table:
// docs/architecture.md).
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace parkrl {

using CommandRun = std::function<int()>;

CommandRun add_generate_command(CLI::App& app);
CommandRun add_bench_command(CLI::App& app);
CommandRun add_scan_command(CLI::App& app);
CommandRun add_drive_command(CLI::App& app);
CommandRun add_train_command(CLI::App& app);
CommandRun add_eval_command(CLI::App& app);
CommandRun add_render_command(CLI::App& app);
CommandRun add_compare_command(CLI::App& app);
CommandRun add_plan_command(CLI::App& app);
CommandRun add_tiers_command(CLI::App& app);
CommandRun add_export_command(CLI::App& app);

}  // namespace parkrl
