#include "trainer/export/onnx_export.h"

#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include <cmath>

#include "core/error.h"
#include "core/text_file.h"
#include "trainer/io/safetensors.h"

namespace parkrl {

namespace {

// A float32 initializer of `shape` holding `values`.
void add_initializer(onnx::GraphProto* g, const std::string& name, const std::vector<int64_t>& shape,
                     const std::vector<float>& values) {
  onnx::TensorProto* t = g->add_initializer();
  t->set_name(name);
  t->set_data_type(onnx::TensorProto::FLOAT);
  for (int64_t d : shape) t->add_dims(d);
  t->set_raw_data(std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float)));
}

onnx::NodeProto* add_node(onnx::GraphProto* g, const std::string& op, const std::vector<std::string>& in,
                          const std::string& out) {
  onnx::NodeProto* n = g->add_node();
  n->set_op_type(op);
  n->set_name(out);
  for (const std::string& s : in) n->add_input(s);
  n->add_output(out);
  return n;
}

void add_float_attribute(onnx::NodeProto* n, const std::string& name, float v) {
  onnx::AttributeProto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::FLOAT);
  a->set_f(v);
}

void add_int_attribute(onnx::NodeProto* n, const std::string& name, int64_t v) {
  onnx::AttributeProto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INT);
  a->set_i(v);
}

void add_ints_attribute(onnx::NodeProto* n, const std::string& name, const std::vector<int64_t>& v) {
  onnx::AttributeProto* a = n->add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INTS);
  for (int64_t x : v) a->add_ints(x);
}

// clamp(x, lo, hi): Clip with its bounds as attributes, opset 9's form.
void add_clip(onnx::GraphProto* g, const std::string& x, float lo, float hi, const std::string& out) {
  onnx::NodeProto* n = add_node(g, "Clip", {x}, out);
  add_float_attribute(n, "min", lo);
  add_float_attribute(n, "max", hi);
}

void batch_value(onnx::ValueInfoProto* v, const std::string& name, int64_t width) {
  v->set_name(name);
  onnx::TypeProto_Tensor* t = v->mutable_type()->mutable_tensor_type();
  t->set_elem_type(onnx::TensorProto::FLOAT);
  t->mutable_shape()->add_dim()->set_dim_param("batch");
  t->mutable_shape()->add_dim()->set_dim_value(width);
}

// What the graph needs of a policy, from its checkpoint tensors and config.
struct Actor {
  bool normalize = false;
  double observation_clip = 0.0;
  Activation activation = Activation::kTanh;
  int layers = 0;
  bool tanh_squash = false;  // SAC: tanh of the mean; PPO: clamp(mean, -c, c) / c
  double action_clip = 1.0;
};

Actor actor_of(const LoadedPolicy& p, const TensorMap& tensors) {
  Actor a;
  if (p.config.algo == Algo::kPpo) {
    const PpoConfig& c = p.config.ppo;
    if (c.actor_head == ActorHead::kGear) {
      throw InputError(p.run_dir.string() + ": the gear head (ppo.actor_head: gear) has no ONNX export yet; "
                       "Gaussian PPO and SAC policies do");
    }
    a = {c.normalize_observations, c.observation_clip, c.activation, 0, false, c.action_clip};
  } else {
    const SacConfig& c = p.config.sac;
    a = {c.normalize_observations, c.observation_clip, Activation::kRelu, 0, true, 1.0};
  }
  while (tensors.count("actor." + std::to_string(a.layers) + ".weight")) ++a.layers;
  if (a.layers == 0) throw InputError(p.run_dir.string() + ": the checkpoint holds no actor layers");
  return a;
}

// Stage 1: (x - mean) / sqrt(var + 1e-8), clipped: the trainer's
// normaliser (rl/running_stats.h), there in double, here in float.
std::string add_normaliser(onnx::GraphProto* g, const TensorMap& tensors, const Actor& actor, int obs, std::string x) {
  if (!actor.normalize) return x;
  const std::vector<double> mean = tensors.at("obs_stats.mean").as_f64(), var = tensors.at("obs_stats.var").as_f64();
  std::vector<float> m(mean.begin(), mean.end()), sd(static_cast<size_t>(obs));
  for (size_t k = 0; k < sd.size(); ++k) sd[k] = static_cast<float>(std::sqrt(var[k] + 1e-8));
  add_initializer(g, "obs_mean", {obs}, m);
  add_initializer(g, "obs_std", {obs}, sd);
  add_node(g, "Sub", {x, "obs_mean"}, "obs_centred");
  add_node(g, "Div", {"obs_centred", "obs_std"}, "obs_scaled");
  const float clip = static_cast<float>(actor.observation_clip);
  add_clip(g, "obs_scaled", -clip, clip, "obs_normalised");
  return "obs_normalised";
}

// Stage 2: the MLP (rl/mlp.h): Gemm per layer, the activation between.
std::string add_layers(onnx::GraphProto* g, const TensorMap& tensors, const Actor& actor, std::string x) {
  for (int l = 0; l < actor.layers; ++l) {
    const std::string p = "actor." + std::to_string(l);
    const Tensor& w = tensors.at(p + ".weight");  // [out, in], row-major: Gemm with transB
    add_initializer(g, p + ".weight", w.shape, w.as_f32());
    add_initializer(g, p + ".bias", tensors.at(p + ".bias").shape, tensors.at(p + ".bias").as_f32());
    const std::string z = p + ".z";
    add_int_attribute(add_node(g, "Gemm", {x, p + ".weight", p + ".bias"}, z), "transB", 1);
    x = z;
    if (l + 1 == actor.layers) break;  // the last layer is linear
    const std::string h = p + ".out";
    if (actor.activation == Activation::kTanh) {
      add_node(g, "Tanh", {z}, h);
    } else if (actor.activation == Activation::kRelu) {
      add_node(g, "Relu", {z}, h);
    } else {  // swish: z * sigmoid(z)
      add_node(g, "Sigmoid", {z}, p + ".sigmoid");
      add_node(g, "Mul", {z, p + ".sigmoid"}, h);
    }
    x = h;
  }
  return x;
}

// Stage 3: the deterministic action from the actor's output.
void add_head(onnx::GraphProto* g, const Actor& actor, int act, const std::string& x) {
  if (actor.tanh_squash) {
    // SAC's actor gives [mean, log_std]: the action is tanh(mean).
    onnx::NodeProto* slice = add_node(g, "Slice", {x}, "mean");
    add_ints_attribute(slice, "starts", {0});
    add_ints_attribute(slice, "ends", {act});
    add_ints_attribute(slice, "axes", {1});
    add_node(g, "Tanh", {"mean"}, kOnnxOutput);
    return;
  }
  // PPO: clamp(mean, -c, c) / c (rl/ppo.cpp's env_action).
  const float c = static_cast<float>(actor.action_clip);
  add_initializer(g, "action_scale", {1}, {c});
  add_clip(g, x, -c, c, "action_clipped");
  add_node(g, "Div", {"action_clipped", "action_scale"}, kOnnxOutput);
}

}  // namespace

std::string onnx_model_bytes(LoadedPolicy& policy) {
  const TensorMap tensors = policy.agent->tensors();
  const Actor actor = actor_of(policy, tensors);
  onnx::ModelProto model;
  model.set_ir_version(onnx::IR_VERSION_2019_1_22);  // IR 4, opset 9's
  model.set_producer_name("parkrl");
  model.set_doc_string("the deterministic action of " + policy.run_dir.string() + " (" + to_string(policy.config.algo) + ")");
  onnx::OperatorSetIdProto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  onnx::GraphProto* g = model.mutable_graph();
  g->set_name("parkrl_actor");
  batch_value(g->add_input(), kOnnxInput, policy.observation_size);
  batch_value(g->add_output(), kOnnxOutput, policy.action_size);
  const std::string normalised = add_normaliser(g, tensors, actor, policy.observation_size, kOnnxInput);
  add_head(g, actor, policy.action_size, add_layers(g, tensors, actor, normalised));
  try {
    onnx::checker::check_model(model);
  } catch (const std::exception& e) {
    throw std::logic_error(std::string("parkrl wrote an ONNX graph its checker refuses: ") + e.what());
  }
  return model.SerializeAsString();
}

void export_onnx(LoadedPolicy& policy, const std::string& path) { write_text_file_atomic(path, onnx_model_bytes(policy)); }

}  // namespace parkrl
