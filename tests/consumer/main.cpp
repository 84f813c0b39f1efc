// An outside application using the installed handloco::core: builds a tiny
// model in code, classifies one frame and moves a viewpoint with it.

#include <handloco/pipe/features.hpp>
#include <handloco/pipe/locomotion.hpp>
#include <handloco/pipe/model_file.hpp>
#include <handloco/pipe/pipeline.hpp>
// The flat path of releases before the stage folders: an installed one-line forward (one release).
#include <handloco/capture_reader.hpp>

#include <cstdio>

int main() {
  using namespace handloco;
  // One linear softmax layer over paper168 that always prefers "fist".
  DenseLayer layer{Eigen::MatrixXf::Zero(3, 168), Eigen::VectorXf(3), Activation::Softmax};
  layer.bias << 5, 0, 0;
  GestureModel model("paper168", Eigen::VectorXf::Zero(168), Eigen::VectorXf::Ones(168),
                     {"fist", "pointing", "unknown"}, Mlp({layer}));

  HandFrame frame;
  frame.active = true;
  // Joints 1 cm apart along -z: a hand with no collapsed bone (a hand whose
  // joints coincide is never classified).
  for (std::size_t j = 0; j < frame.joints.size(); ++j) {
    frame.joints[j].flags = location_flags::kAll;
    frame.joints[j].position.z() = -0.01f * static_cast<float>(j);
  }
  Pipeline pipeline(model, "consumer");
  pipeline.step(frame);
  frame.t_ns = 1'000'000;
  for (JointPose& joint : frame.joints) joint.position.x() += 0.25f;  // the fist moves 25 cm right
  const StepResult& result = pipeline.step(frame);
  const bool ok = result.mode == Mode::Translation && std::abs(result.view.position.x() - 0.25) < 1e-6;
  std::printf("consumer: mode %s, view x %.3f -> %s\n", std::string(mode_name(result.mode)).c_str(),
              result.view.position.x(), ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
