// parkrl compare: runs side by side. Each argument is a metrics.json (from
// parkrl eval) or a progress.csv (training log), optionally "label=path";
// files with the same label are the seeds of one group. Prints (and writes
// with --out) the groups' table and Welch's t / Cohen's d on returns with
// the success-rate difference, first group against the others (or every
// pair with --all-pairs).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/text_file.h"
#include "trainer/stats/comparison.h"

namespace parkrl {

namespace {

struct CompareFlags {
  std::vector<std::string> files;
  std::string out_file;
  bool all_pairs = false;
  uint64_t seed = 1;
};

int run_compare(const CompareFlags& f) {
  const std::vector<RunGroup> groups = group_run_files(f.files);
  std::vector<PairComparison> pairs;
  uint64_t stream = f.seed;
  for (size_t i = 0; i < groups.size(); ++i) {
    for (size_t j = i + 1; j < groups.size(); ++j) {
      if (i == 0 || f.all_pairs) pairs.push_back(compare_groups(groups[i], groups[j], stream++));
    }
  }
  const std::string md = comparison_markdown(groups, pairs);
  std::fputs(md.c_str(), stdout);
  if (!f.out_file.empty()) {
    write_text_file_atomic(f.out_file, md);
    std::printf("wrote %s\n", f.out_file.c_str());
  }
  return 0;
}

}  // namespace

CommandRun add_compare_command(CLI::App& app) {
  auto f = std::make_shared<CompareFlags>();
  app.add_option("files", f->files, "metrics.json or progress.csv files, each optionally label=path")->required()->expected(1, -1);
  app.add_flag("--all-pairs", f->all_pairs, "compare every pair of groups (default: the first against the others)");
  app.add_option("--out", f->out_file, "also write the Markdown here");
  app.add_option("--seed", f->seed, "bootstrap seed")->capture_default_str();
  return [f] { return run_compare(*f); };
}

}  // namespace parkrl
