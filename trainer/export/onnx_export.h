// A trained policy's actor as an ONNX model (docs/python.md, "ONNX"): the
// observation normaliser, the MLP and the action mapping of the
// deterministic action `parkrl eval` takes, so that any ONNX runtime gives
// the same actions from raw observations. Built with the ONNX library's own
// protobuf classes and checked with its checker before it is written.
#pragma once

#include <string>

#include "trainer/evaluate.h"

namespace parkrl {

// The graph's input ("observation", float32 [batch, observation_size]) and
// output ("action", float32 [batch, action_size]).
inline constexpr const char* kOnnxInput = "observation";
inline constexpr const char* kOnnxOutput = "action";
// Opset 9, as ML-Agents exports for Unity: every runtime reads it, and its
// Clip and Slice take their bounds as attributes, which OpenCV 4.6's
// importer (the runtime the tests check against) requires.
inline constexpr int kOnnxOpset = 9;

// The model's bytes. InputError for a policy the graph cannot express yet
// (PPO's gear head).
std::string onnx_model_bytes(LoadedPolicy& policy);
// Writes onnx_model_bytes to `path` whole or not at all.
void export_onnx(LoadedPolicy& policy, const std::string& path);

}  // namespace parkrl
