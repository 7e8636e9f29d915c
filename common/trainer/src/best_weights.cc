#include "best_weights.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "flatslide/atomic_dir.h"

namespace flatslide {

BestWeights::BestWeights(const std::filesystem::path& out_dir, bool resume)
    : dir_(out_dir / "best") {
  if (!resume) {
    std::filesystem::remove_all(dir_);
    std::filesystem::remove_all(dir_.string() + ".old");  // else readable_directory finds it
    return;
  }
  const std::filesystem::path file = readable_directory(dir_) / "eval.txt";
  if (!std::filesystem::exists(file)) return;
  std::ifstream in(file);
  std::string k1, k2;
  if (!(in >> k1 >> env_steps_ >> k2 >> success_rate_) || k1 != "env_steps" ||
      k2 != "success_rate") {
    throw std::runtime_error(file.string() + ": expected 'env_steps N' and 'success_rate X'");
  }
}

bool BestWeights::offer(Agent& agent, double success_rate, int64_t env_steps) {
  if (exists() && !(success_rate > success_rate_)) return false;
  write_directory_atomically(dir_, [&](const std::filesystem::path& tmp) {
    agent.save(tmp / "agent");
    std::ofstream out(tmp / "eval.txt");
    out.precision(17);
    out << "env_steps " << env_steps << "\nsuccess_rate " << success_rate << "\n";
    if (!out.flush()) throw std::runtime_error("cannot write " + (tmp / "eval.txt").string());
  });
  success_rate_ = success_rate;
  env_steps_ = env_steps;
  return true;
}

std::filesystem::path BestWeights::agent_dir() const { return readable_directory(dir_) / "agent"; }

}  // namespace flatslide
