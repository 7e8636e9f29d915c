#include "flatslide/demonstrations.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "flatslide/atomic_dir.h"
#include "flatslide/expert.h"
#include "flatslide/protocol.h"
#include "flatslide/recorder.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/simulator.h"
#include "flatslide/scenegen.h"

namespace flatslide {

struct DemonstrationRecorder::Impl {
  AppConfig app;
  CurriculumConfig curriculum;
  int episodes;
  uint64_t seed;
  SlideEnv env;
  ScriptedExpert expert;
  EpisodeRecorder recorder;
  CurriculumController rule;  // targets_for() only
  int next_episode = 0;
  int stride = 1;
  DemonstrationSummary summary;

  Impl(const AppConfig& a, const CurriculumConfig& c, int n, int n_step, double gamma, uint64_t s,
       int first, int step)
      : app(a), curriculum(c), episodes(n), seed(s), env(EnvConfig{a.sim, a.task, a.reward}),
        recorder(n_step, gamma), rule(c, s), next_episode(first), stride(step) {
    if (first < 0 || step < 1) {
      throw std::invalid_argument("DemonstrationRecorder: first must be >= 0 and stride >= 1");
    }
  }
};

DemonstrationRecorder::DemonstrationRecorder(const AppConfig& app,
                                             const CurriculumConfig& curriculum, int episodes,
                                             int n_step, double gamma, uint64_t seed, int first,
                                             int stride)
    : impl_(std::make_unique<Impl>(app, curriculum, episodes, n_step, gamma, seed, first,
                                   stride)) {}

DemonstrationRecorder::~DemonstrationRecorder() = default;

bool DemonstrationRecorder::done() const { return impl_->next_episode >= impl_->episodes; }

std::vector<Transition> DemonstrationRecorder::next() {
  Impl& s = *impl_;
  std::vector<Transition> out;
  if (done()) return out;
  const int i = s.next_episode;
  s.next_episode += s.stride;
  const int counts = s.curriculum.max_objects - s.curriculum.min_objects + 1;
  const int objects = s.curriculum.min_objects + i % counts;
  const Scene scene = random_scene(s.app.table, s.app.sim.workspace, s.app.scenes, objects,
                                   s.rule.targets_for(objects), derive_seed(s.seed, i));
  s.env.reset(scene);
  s.recorder.begin(s.env, {static_cast<uint64_t>(i), /*actor_id=*/0, false});
  s.expert.begin_episode(s.env, static_cast<uint64_t>(i));
  while (!s.env.done()) {
    const SlideAction a = s.expert.act(s.env);
    s.recorder.observe(a, s.env.step(a));
  }
  ++s.summary.episodes;
  s.summary.successes += s.env.end() == EpisodeEnd::kSuccess ? 1 : 0;
  for (Transition& t : s.recorder.transitions()) out.push_back(std::move(t));
  s.recorder.clear_output();
  s.summary.transitions += out.size();
  return out;
}

const DemonstrationSummary& DemonstrationRecorder::summary() const { return impl_->summary; }

std::vector<Transition> expert_demonstrations(const AppConfig& app,
                                              const CurriculumConfig& curriculum, int episodes,
                                              int n_step, double gamma, uint64_t seed,
                                              DemonstrationSummary* summary, int threads,
                                              std::atomic<int>* finished) {
  threads = std::max(1, std::min(threads, std::max(1, episodes)));
  // per_thread[t][e]: the transitions of episode t + e * threads.
  std::vector<std::vector<std::vector<Transition>>> per_thread(threads);
  std::vector<DemonstrationSummary> sums(threads);
  std::vector<std::string> errors(threads);
  const auto work = [&](int t) {
    try {
      DemonstrationRecorder r(app, curriculum, episodes, n_step, gamma, seed, t, threads);
      while (!r.done()) {
        per_thread[t].push_back(r.next());
        if (finished) ++*finished;
      }
      sums[t] = r.summary();
    } catch (const std::exception& e) {
      errors[t] = e.what();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& th : pool) th.join();
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error("recording demonstrations: " + e);
  }
  std::vector<Transition> out;
  DemonstrationSummary total;
  for (int i = 0; i < episodes; ++i) {
    for (Transition& t : per_thread[i % threads][i / threads]) out.push_back(std::move(t));
  }
  for (const DemonstrationSummary& s : sums) {
    total.episodes += s.episodes;
    total.successes += s.successes;
    total.transitions += s.transitions;
  }
  if (summary) *summary = total;
  return out;
}

uint64_t demonstration_settings(const AppConfig& app, const CurriculumConfig& curriculum) {
  // The world seed left out: the recorder draws from its own seed (the
  // file's `seed` field), so runs that differ only in the world seed share
  // one file.
  AppConfig world = app;
  world.seed = 0;
  std::ostringstream o;
  o << dump_app_config(world) << "\ncurriculum: " << curriculum.min_objects << ' '
    << curriculum.max_objects << ' ' << static_cast<int>(curriculum.targets) << "\n"
    << "sim model version: " << kSimModelVersion << "\n";
  return protocol::fnv1a64(o.str());
}

namespace {

std::filesystem::path info_path(const std::filesystem::path& file) {
  return file.string() + ".txt";
}

// Key -> value of FILE.txt; throws naming the file when it is unreadable.
std::map<std::string, std::string> read_info_text(const std::filesystem::path& text) {
  std::ifstream in(text);
  if (!in) throw std::runtime_error(text.string() + ": cannot read (no demonstration file?)");
  std::map<std::string, std::string> kv;
  std::string key, value;
  while (in >> key >> value) kv[key] = value;
  if (kv["version"] != "1") {
    throw std::runtime_error(text.string() + ": version '" + kv["version"] +
                             "' is not 1 (not a demonstration file of this build)");
  }
  return kv;
}

DemonstrationFileInfo parse_info(const std::filesystem::path& text) {
  const auto kv = read_info_text(text);
  DemonstrationFileInfo info;
  const auto field = [&](const char* key) -> const std::string& {
    const auto it = kv.find(key);
    if (it == kv.end()) throw std::runtime_error(text.string() + ": no '" + key + "' line");
    return it->second;
  };
  try {
    info.episodes = std::stoi(field("episodes"));
    info.seed = std::stoull(field("seed"));
    info.n_step = std::stoi(field("n_step"));
    info.gamma = std::stod(field("gamma"));
    info.settings = std::stoull(field("settings"));
    info.successes = std::stoi(field("successes"));
    info.transitions = std::stoull(field("transitions"));
  } catch (const std::logic_error&) {  // std::stoi and the like
    throw std::runtime_error(text.string() + ": a field is not a number");
  }
  return info;
}

std::string mismatch(const DemonstrationFileInfo& found, const DemonstrationFileInfo& expected) {
  const auto differ = [](const char* what, const auto& f, const auto& e) {
    std::ostringstream o;
    o.precision(17);
    o << what << " is " << f << " in the file, " << e << " for this run";
    return o.str();
  };
  if (found.episodes != expected.episodes) return differ("episodes", found.episodes, expected.episodes);
  if (found.seed != expected.seed) return differ("seed", found.seed, expected.seed);
  if (found.n_step != expected.n_step) return differ("n_step", found.n_step, expected.n_step);
  if (found.gamma != expected.gamma) return differ("gamma", found.gamma, expected.gamma);
  if (found.settings != expected.settings) {
    return differ("settings (world and curriculum hash)", found.settings, expected.settings);
  }
  return "";
}

}  // namespace

void write_demonstration_file(const std::filesystem::path& file,
                              const std::vector<Transition>& transitions,
                              const DemonstrationFileInfo& info) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  ReplayBuffer buffer(plain_buffer_options(transitions.size()));
  for (const Transition& t : transitions) buffer.insert(t);
  // The data first, and the old FILE.txt gone before the new data replaces
  // FILE: a FILE.txt always describes the FILE beside it.
  write_file_atomically(file, [&](const std::filesystem::path& tmp) {
    {
      std::ofstream out(tmp, std::ios::binary);
      buffer.save(out);
      if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::filesystem::remove(info_path(file));
  });
  write_file_atomically(info_path(file), [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp);
    out.precision(17);
    out << "version 1\nepisodes " << info.episodes << "\nseed " << info.seed << "\nn_step "
        << info.n_step << "\ngamma " << info.gamma << "\nsettings " << info.settings
        << "\nsuccesses " << info.successes << "\ntransitions " << transitions.size() << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  });
}

std::string demonstration_file_mismatch(const std::filesystem::path& file,
                                        const DemonstrationFileInfo& expected) {
  try {
    if (!std::filesystem::exists(file)) return file.string() + " does not exist";
    const std::string why = mismatch(parse_info(info_path(file)), expected);
    return why.empty() ? "" : info_path(file).string() + ": " + why;
  } catch (const std::exception& e) {
    return e.what();
  }
}

std::vector<Transition> read_demonstration_file(const std::filesystem::path& file,
                                                const DemonstrationFileInfo& expected,
                                                DemonstrationFileInfo* found) {
  const DemonstrationFileInfo info = parse_info(info_path(file));
  if (const std::string why = mismatch(info, expected); !why.empty()) {
    throw std::runtime_error(info_path(file).string() + ": " + why +
                             " (record it again: build/tools/record_demos)");
  }
  ReplayBuffer buffer(plain_buffer_options(info.transitions));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    buffer.load(in);
  } catch (const SnapshotError& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  if (buffer.size() != info.transitions) {
    throw std::runtime_error(file.string() + ": holds " + std::to_string(buffer.size()) +
                             " transitions, " + info_path(file).string() + " says " +
                             std::to_string(info.transitions));
  }
  std::vector<Transition> out;
  out.reserve(buffer.size());
  for (std::size_t i = 0; i < buffer.size(); ++i) out.push_back(buffer.at(i));
  if (found) *found = info;
  return out;
}

}  // namespace flatslide
