// plot_metrics: draws the learning curve of a training run from its
// metrics.jsonl (written by the trainer) as a PNG. See --help.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "flatslide/cli.h"

namespace flatslide {
namespace {

// The number after "key": in a flat JSON line, or NaN.
double number_field(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const size_t at = line.find(k);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(line.c_str() + at + k.size(), nullptr);
}

bool has(const std::string& line, const std::string& text) {
  return line.find(text) != std::string::npos;
}

struct Curve {
  std::vector<cv::Point2d> points;  // (env steps, success %)
  cv::Scalar colour;
  std::string label;
};

// The text after "key":" in a flat JSON line, up to the closing quote.
std::string string_field(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\":\"";
  const size_t at = line.find(k);
  if (at == std::string::npos) return "";
  const size_t end = line.find('"', at + k.size());
  return line.substr(at + k.size(), end == std::string::npos ? std::string::npos : end - at - k.size());
}

struct Series {
  Curve train{{}, {200, 120, 40}, "training episodes (success, rolling 100)"};
  // Greedy evaluations, one curve per suite ("" for the trainer's own scenes).
  std::map<std::string, Curve> evals;
  // The curriculum's mean object count mu, drawn on the right axis (0-10).
  Curve mu{{}, {60, 160, 60}, "curriculum mu (objects, right axis)"};
  double max_steps = 1;
};

cv::Scalar suite_colour(size_t i) {
  static const cv::Scalar palette[] = {{40, 40, 200}, {180, 60, 160}, {200, 160, 0},
                                       {0, 120, 220}, {120, 80, 40}, {100, 100, 100}};
  return palette[i % 6];
}

Series read_series(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Series s;
  std::deque<int> recent;
  int wins = 0;
  std::string line;
  while (std::getline(in, line)) {
    const double steps = number_field(line, "env_steps");
    if (std::isnan(steps)) continue;
    s.max_steps = std::max(s.max_steps, steps);
    if (has(line, "\"type\":\"episode\"")) {
      const int win = has(line, "\"success\":true") ? 1 : 0;
      recent.push_back(win);
      wins += win;
      if (recent.size() > 100) {
        wins -= recent.front();
        recent.pop_front();
      }
      s.train.points.push_back({steps, 100.0 * wins / recent.size()});
      const double mu = number_field(line, "curriculum/mu");
      if (mu > 0 && (s.mu.points.empty() || s.mu.points.back().y != 10.0 * mu)) {
        if (!s.mu.points.empty()) s.mu.points.push_back({steps, s.mu.points.back().y});
        s.mu.points.push_back({steps, 10.0 * mu});  // 10% per object on the right axis
      }
    } else if (has(line, "\"type\":\"eval\"")) {
      const std::string suite = string_field(line, "suite");
      auto [it, fresh] = s.evals.try_emplace(suite);
      if (fresh) {
        it->second.colour = suite_colour(s.evals.size() - 1);
        it->second.label = "greedy evaluation" + (suite.empty() ? "" : " " + suite) + " (success)";
      }
      it->second.points.push_back({steps, 100.0 * number_field(line, "success_rate")});
    }
  }
  if (!s.mu.points.empty()) s.mu.points.push_back({s.max_steps, s.mu.points.back().y});
  return s;
}

void draw(const Series& s, const std::string& title, const std::string& out) {
  const int w = 900, h = 520, left = 70, right = 45, top = 50, bottom = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](cv::Point2d p) {
    return cv::Point(left + int((w - left - right) * p.x / s.max_steps),
                     h - bottom - int((h - top - bottom) * p.y / 100.0));
  };
  for (int pct = 0; pct <= 100; pct += 20) {
    cv::line(img, px({0, double(pct)}), px({s.max_steps, double(pct)}), {225, 225, 225}, 1);
    cv::putText(img, std::to_string(pct) + "%", px({0, double(pct)}) + cv::Point(-55, 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {80, 80, 80}, 1, cv::LINE_AA);
  }
  for (int i = 0; i <= 4; ++i) {
    const double x = s.max_steps * i / 4;
    cv::putText(img, std::to_string(int64_t(x)), px({x, 0}) + cv::Point(-20, 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {80, 80, 80}, 1, cv::LINE_AA);
  }
  cv::putText(img, "environment steps", {w / 2 - 70, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              {60, 60, 60}, 1, cv::LINE_AA);
  cv::putText(img, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {20, 20, 20}, 1, cv::LINE_AA);
  if (!s.mu.points.empty()) {
    for (int n = 0; n <= 10; n += 2) {
      cv::putText(img, std::to_string(n), px({s.max_steps, 10.0 * n}) + cv::Point(8, 5),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, s.mu.colour, 1, cv::LINE_AA);
    }
  }
  std::vector<const Curve*> curves = {&s.train};
  for (const auto& [suite, c] : s.evals) curves.push_back(&c);
  if (!s.mu.points.empty()) curves.push_back(&s.mu);
  int legend_y = top + 15;
  for (const Curve* c : curves) {
    const bool dots = c != &s.train && c != &s.mu;
    for (size_t i = 1; i < c->points.size(); ++i) {
      cv::line(img, px(c->points[i - 1]), px(c->points[i]), c->colour, 2, cv::LINE_AA);
    }
    for (const auto& p : c->points) {
      if (dots) cv::circle(img, px(p), 4, c->colour, cv::FILLED, cv::LINE_AA);
    }
    cv::line(img, {left + 15, legend_y}, {left + 45, legend_y}, c->colour, 2);
    cv::putText(img, c->label, {left + 55, legend_y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {40, 40, 40}, 1, cv::LINE_AA);
    legend_y += 20;
  }
  if (!cv::imwrite(out, img)) throw std::runtime_error("cannot write " + out);
}

struct Options {
  std::string in, out = "learning_curve.png", title = "learning curve";
};

constexpr const char* kDescription =
    "Draws training success (rolling mean of 100 episodes), greedy\n"
    "evaluation success (one curve per suite) and, when the run had a\n"
    "curriculum, its mean object count mu against environment steps.\n"
    "Reads the in-process trainer's and the distributed learner's metrics.";

void declare(cli::Parser& p, Options& o) {
  p.positional("METRICS.jsonl", o.in, "the run's metrics").required();
  p.option("--out", o.out, "FILE.png", "the picture");
  p.option("--title", o.title, "TEXT", "its title");
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("plot_metrics", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] {
    draw(read_series(o.in), o.title, o.out);
    std::printf("%s\n", o.out.c_str());
    return 0;
  });
}
