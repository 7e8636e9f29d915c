// render_scene: draws a scene file, or one scene of a suite file, top-down
// to a PNG (flatslide_render). See --help.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "flatslide/render.h"
#include "flatslide/scene_file.h"
#include "flatslide/scenegen.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Options {
  std::string scene_path;  // a scene file, or
  std::string suite_path;  // a suite file with
  int index = 0;           // this scene index
  std::string out = "scene.png";
  double px_per_m = 1200;
  std::string title;       // "" = automatic
  bool robot = true;
  bool camera = true;
  bool corridors = false;
  std::vector<PusherPath> paths;
  std::vector<int> fallen;
};

constexpr const char* kDescription =
    "Draws the scene from above: table (graspable edges green), camera region\n"
    "(dashed), robot base and reach arc, targets purple, obstacles blue-grey,\n"
    "object indices, pusher paths as orange arrows. The scene: SCENE.yaml, or\n"
    "scene --index of --suite (exactly one of them).";

// "X0,Y0,X1,Y1" in metres, table frame.
PusherPath parse_path(const std::string& text) {
  const std::vector<double> v = cli::parse_list<double>(text);
  if (v.size() != 4) throw cli::UsageError("'" + text + "' is not four numbers X0,Y0,X1,Y1");
  return {{v[0], v[1]}, {v[2], v[3]}};
}

void declare(cli::Parser& p, Options& o) {
  p.positional("SCENE.yaml", o.scene_path, "a scene file (format: flatslide/scene_file.h)");
  p.option("--suite", o.suite_path, "FILE", "a suite file");
  p.option("--index", o.index, "I", "the scene of the suite");
  p.option("--out", o.out, "FILE.png", "output image");
  p.option("--scale", o.px_per_m, "PX_PER_M", "pixels per metre");
  p.option("--title", o.title, "TEXT", "title line")
      .shows_default("file, index, counts, challenging or not");
  p.action("--path", "X0,Y0,X1,Y1", "a pusher path in metres, table frame; repeatable",
           [&o](const std::string& v) { o.paths.push_back(parse_path(v)); });
  p.option("--fallen", o.fallen, "I", "draw object I as fallen (faded, crossed); repeatable");
  p.flag("--corridors", o.corridors, "outline each target's slide corridors to the graspable edges");
  p.flag("--no-robot", o.robot, "leave out the robot base and reach", false);
  p.flag("--no-camera", o.camera, "leave out the camera region", false);
}

// Loads the scene and fills an automatic title. Throws on a bad file/index.
Scene load(const Options& o, std::string& title) {
  Scene scene;
  if (!o.suite_path.empty()) {
    const Suite suite = load_suite_file(o.suite_path);
    if (o.index < 0 || o.index >= static_cast<int>(suite.scenes.size())) {
      throw std::runtime_error(o.suite_path + ": --index " + std::to_string(o.index) +
                               " out of range [0, " + std::to_string(suite.scenes.size()) + ")");
    }
    scene = suite.scenes[o.index];
    title = "suite " + suite.name + " v" + std::to_string(suite.version) + ", scene " +
            std::to_string(o.index);
  } else {
    scene = load_scene_file(o.scene_path);
    title = std::filesystem::path(o.scene_path).filename().string();
  }
  title += ": " + std::to_string(scene.objects.size()) + " objects, " +
           std::to_string(scene.target_count()) + " targets" +
           (is_challenging(scene) ? ", challenging" : "");
  return scene;
}

int run(const Options& o) {
  if (o.scene_path.empty() == o.suite_path.empty()) {
    throw cli::UsageError("give exactly one of SCENE.yaml or --suite FILE");
  }
  std::string auto_title;
  const Scene scene = load(o, auto_title);
  RenderOptions r;
  r.px_per_m = o.px_per_m;
  r.show_robot = o.robot;
  r.show_camera_region = o.camera;
  r.show_corridors = o.corridors;
  r.title = o.title.empty() ? auto_title : o.title;
  r.paths = o.paths;
  r.fallen.assign(scene.objects.size(), false);
  for (int i : o.fallen) {
    if (i >= 0 && i < static_cast<int>(scene.objects.size())) r.fallen[i] = true;
  }
  const cv::Mat img = render_scene(scene, r);
  if (!cv::imwrite(o.out, img)) {
    std::fprintf(stderr, "render_scene: could not write '%s'\n", o.out.c_str());
    return 1;
  }
  std::printf("%s: %dx%d px\n", o.out.c_str(), img.cols, img.rows);
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("render_scene", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
