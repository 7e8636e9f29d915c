// The learning side of a run, read from YAML (deploy/config/train.yaml by
// default; the world - physics, task, reward, scenes - stays in
// deploy/config/default.yaml). Sections: trainer, agent, replay,
// observation; every key optional (absent keys keep the defaults of
// TrainerConfig, PerObjectTd3Config, ReplayConfig, ObservationConfig). Errors are
// ConfigError naming file, line, key and the allowed range, like the app
// config's. Reference: docs/learning.md.
#pragma once

#include <string>

#include "flatslide/trainer.h"

namespace flatslide {

struct TrainSettings {
  TrainerConfig trainer;
  PerObjectTd3Config agent;               // section agent: the TD3 settings every algorithm uses
  Algorithm algorithm = Algorithm::kPerObjectTd3;  // agent.algorithm
  BaselineConfig baseline;        // agent.max_objects, agent.baseline_*_hidden
  AgentConfig agent_config() const { return {algorithm, agent, baseline}; }
  ReplayConfig replay;
  ObservationConfig observation;
};

inline constexpr const char* kDefaultTrainSettingsPath = "deploy/config/train.yaml";
std::string default_train_settings_path();  // repository_root() + the path above

TrainSettings load_train_settings(const std::string& path);
TrainSettings parse_train_settings(const std::string& yaml_text, const std::string& name);
// Every key, as YAML that parse_train_settings reads back to the same values.
std::string dump_train_settings(const TrainSettings& settings);

// The settings file of an agent checkpoint (RUN/checkpoint): `explicit_path`
// when not empty; else RUN/train.yaml when it exists (the trainer and the
// learner write it beside their checkpoint; runs of older builds have
// none); else "" (the defaults).
std::string checkpoint_train_settings_path(const std::string& checkpoint_dir,
                                           const std::string& explicit_path);
// The settings of that file (the defaults when there is none); one line on
// stderr, "TOOL: agent settings from SOURCE", says which.
TrainSettings load_checkpoint_train_settings(const std::string& checkpoint_dir,
                                             const std::string& explicit_path, const char* tool);

}  // namespace flatslide
