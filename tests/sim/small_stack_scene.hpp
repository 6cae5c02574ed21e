#pragma once
// A real mid-flight MuJoCo fatal error for the tests (NOTES "Step cost, fatal
// errors"): the flat scene with <size nstack="150"/> compiles and hovers, and
// the first ground contact overflows MuJoCo's stack ("Stack overflow").
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace test_util {

/// Writes the small-stack copy of models/scene_flat.xml (and the two files it
/// includes) into `dir`; returns the scene's path, for sim.model_file.
inline std::string writeSmallStackScene(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path models = fs::path(RMPCATCH_SOURCE_DIR) / "models";
  fs::create_directories(dir);
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  fs::copy_file(models / "hexacopter.xml", dir / "hexacopter.xml", fs::copy_options::overwrite_existing);
  // A user scene flown under the net catch rule needs a target it can touch.
  std::string target = read(models / "target.xml");
  const std::size_t body = target.find("<body name=\"target\"");
  const std::size_t body_end = body == std::string::npos ? body : target.find('>', body);
  if (body_end == std::string::npos) throw std::runtime_error("target.xml: no body 'target'");
  target.insert(body_end + 1, "\n<geom name=\"touch\" type=\"sphere\" size=\"0.15\" contype=\"0\" conaffinity=\"1\" group=\"3\" density=\"0\"/>");
  std::ofstream(dir / "target.xml") << target;
  std::string xml = read(models / "scene_flat.xml");
  const std::size_t open = xml.find("<mujoco");
  const std::size_t end = open == std::string::npos ? open : xml.find('>', open);
  if (end == std::string::npos) throw std::runtime_error("scene_flat.xml: no <mujoco> element");
  xml.insert(end + 1, "\n  <size nstack=\"150\"/>");
  const fs::path scene = dir / "scene_small_stack.xml";
  std::ofstream(scene) << xml;
  return scene.string();
}

}  // namespace test_util
