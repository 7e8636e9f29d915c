// render_scene: draws a scene file, or one scene of a suite file, top-down
// to a PNG (flatslide_render). See --help.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "flatslide/render.h"
#include "flatslide/scene_file.h"
#include "flatslide/scenegen.h"

#include "cli.h"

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

void print_help() {
  std::puts(
      "usage: render_scene (SCENE.yaml | --suite SUITE.yaml [--index I]) [--out FILE.png]\n"
      "                    [--scale PX_PER_M] [--title TEXT] [--path X0,Y0,X1,Y1]...\n"
      "                    [--fallen I]... [--corridors] [--no-robot] [--no-camera] [--help]\n"
      "\n"
      "Draws the scene from above: table (graspable edges green), camera region\n"
      "(dashed), robot base and reach arc, targets purple, obstacles blue-grey,\n"
      "object indices, pusher paths as orange arrows.\n"
      "\n"
      "  SCENE.yaml       a scene file (format: flatslide/scene_file.h)\n"
      "  --suite FILE     a suite file; --index I picks scene I (default 0)\n"
      "  --out FILE.png   output image (default scene.png)\n"
      "  --scale S        pixels per metre (default 1200)\n"
      "  --title TEXT     title line (default: file, index, counts, challenging or not)\n"
      "  --path X0,Y0,X1,Y1  a pusher path in metres, table frame; repeatable\n"
      "  --fallen I       draw object I as fallen (faded, crossed); repeatable\n"
      "  --corridors      outline each target's slide corridors to the graspable edges\n"
      "  --no-robot       leave out the robot base and reach\n"
      "  --no-camera      leave out the camera region");
}

bool parse_path(const char* s, PusherPath& p) {
  return std::sscanf(s, "%lf,%lf,%lf,%lf", &p.start.x, &p.start.y, &p.end.x, &p.end.y) == 4;
}

// Returns false (after printing why) on a bad command line.
bool parse(int argc, char** argv, Options& o, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    PusherPath path;
    if (a == "--help" || a == "-h") { help = true; continue; }
    if (a == "--no-robot") { o.robot = false; continue; }
    if (a == "--no-camera") { o.camera = false; continue; }
    if (a == "--corridors") { o.corridors = true; continue; }
    if (a.rfind("--", 0) != 0 && o.scene_path.empty()) { o.scene_path = a; continue; }
    if (value == nullptr) {
      std::fprintf(stderr, "render_scene: unknown or incomplete argument '%s' (see --help)\n", a.c_str());
      return false;
    }
    ++i;
    if (a == "--suite") o.suite_path = value;
    else if (a == "--index") o.index = std::atoi(value);
    else if (a == "--out") o.out = value;
    else if (a == "--scale") o.px_per_m = std::atof(value);
    else if (a == "--title") o.title = value;
    else if (a == "--fallen") o.fallen.push_back(std::atoi(value));
    else if (a == "--path" && parse_path(value, path)) o.paths.push_back(path);
    else {
      std::fprintf(stderr, "render_scene: bad argument '%s %s' (see --help)\n", a.c_str(), value);
      return false;
    }
  }
  if (!help && o.scene_path.empty() == o.suite_path.empty()) {
    std::fprintf(stderr, "render_scene: give exactly one of SCENE.yaml or --suite FILE\n");
    return false;
  }
  return true;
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
  return flatslide::cli_main<flatslide::Options>("render_scene", argc, argv, flatslide::parse,
                                               flatslide::print_help, flatslide::run);
}
