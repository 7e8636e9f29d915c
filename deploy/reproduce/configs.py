"""The three config files of one run: the profile's, with the run's settings."""
import os

import yaml

# The expert recorder's seed every run of a profile shares (cluster.yaml
# replay.demo_seed): seed 1's own (1 ^ 0xD3D0), so the world seed varies the
# learner and the actors while B_d is recorded once per profile, count and
# reward (the extra reward is in the recorded rewards, so it has a file of
# its own).
DEMO_SEED = 1 ^ 0xD3D0


def profile_files(root, profile):
    """(world, train) files of a profile; the paper's hold only what differs."""
    folder = os.path.join(root, "deploy", "config", "paper" if profile == "paper" else "")
    return os.path.join(folder, "default.yaml"), os.path.join(folder, "train.yaml")


def load(path):
    with open(path) as f:
        return yaml.safe_load(f) or {}


def section(doc, name):
    value = doc.get(name)
    if value is None:
        value = doc[name] = {}
    return value


def world_config(root, run):
    world = load(profile_files(root, run.profile)[0])
    world["seed"] = run.seed
    section(world, "reward")["extra"] = run.extra
    return world


def train_config(root, run):
    train = load(profile_files(root, run.profile)[1])
    section(train, "agent")["algorithm"] = run.method
    section(train, "curriculum")["max_objects"] = run.objects
    return train


def cluster_config(root, run, run_dir, demo_dir):
    cluster = load(os.path.join(root, "deploy", "config", "cluster.yaml"))
    cluster["run_dir"] = run_dir
    cluster["algorithm1"] = run.alg1
    actor = section(cluster, "actor")
    actor["objects"], actor["targets"] = run.objects, run.targets
    replay = section(cluster, "replay")
    replay["demo_file"] = os.path.join(demo_dir, f"{run.profile}_n{run.objects}_{'er' if run.extra else 'noer'}.replay")
    replay["demo_seed"] = DEMO_SEED
    section(cluster, "evaluator")["suites"] = list(run.suites)
    return cluster


def write_configs(root, run, run_dir, demo_dir):
    """Writes RUN_DIR/given/{default,train,cluster}.yaml; returns their paths."""
    given = os.path.join(run_dir, "given")
    os.makedirs(given, exist_ok=True)
    docs = {"default.yaml": world_config(root, run), "train.yaml": train_config(root, run),
            "cluster.yaml": cluster_config(root, run, run_dir, demo_dir)}
    paths = {}
    for name, doc in docs.items():
        paths[name] = os.path.join(given, name)
        with open(paths[name], "w") as f:
            f.write(f"# deploy/reproduce.sh: run {run.id}\n")
            yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None)
    return paths
