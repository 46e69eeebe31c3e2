// parkrl export: a trained policy out of parkrl's own checkpoint format, as
// an ONNX model of its deterministic action (trainer/export/onnx_export.h).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "trainer/evaluate.h"
#include "trainer/export/onnx_export.h"

namespace parkrl {

namespace {

struct ExportFlags {
  std::string run_dir;
  std::string onnx_file;
};

int run_export(const ExportFlags& f) {
  LoadedPolicy policy = load_policy(f.run_dir);
  export_onnx(policy, f.onnx_file);
  std::printf("wrote %s: %s [batch, %d] -> %s [batch, %d], opset %d\n", f.onnx_file.c_str(), kOnnxInput,
              policy.observation_size, kOnnxOutput, policy.action_size, kOnnxOpset);
  return 0;
}

}  // namespace

CommandRun add_export_command(CLI::App& app) {
  auto f = std::make_shared<ExportFlags>();
  app.add_option("--checkpoint", f->run_dir, "run folder with a checkpoint/")->required();
  app.add_option("--onnx", f->onnx_file, "the ONNX file to write (replaced whole, or left as it was)")->required();
  return [f] { return run_export(*f); };
}

}  // namespace parkrl
