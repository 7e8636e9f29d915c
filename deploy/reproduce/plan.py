"""The runs of the paper's Tables 1 and 2 and Figure 4, and their order.

Table 1 (paper section 5.2): every method trained at N objects (N / 3 of
them targets, N = 3, 6, 9) and tested on the random and challenging suites
of N objects. Ours trains with Algorithm 1 (curriculum up to N,
demonstrations, demo-state starts); the baselines train without it, at N
objects throughout. The baselines run in the paper profile; ours in both
the paper profile and our defaults, so a reader sees what our changes buy.
Table 2: ours at nine objects, Algorithm 1 on/off x extra reward on/off, in
both profiles. Figure 4: the training curves of Table 1's six-object runs.
Table 3 (the paper's real robot, without one): Table 1's nine-object runs
driven through the robot bridge in the simulated lab on r9, c9 and the
novel-object suite n9. A run shared by two of them is trained once.
"""
from dataclasses import dataclass

BASELINES = ("pdqn", "mpdqn", "qtd3", "arbitrary_td3")
METHOD_NAMES = {"ours": "Ours", "pdqn": "P-DQN", "mpdqn": "MP-DQN", "qtd3": "Q-TD3",
                "arbitrary_td3": "ArbitraryTD3"}
PROFILES = ("paper", "ours")
TABLES = ("table1", "table2", "fig4", "table3")


@dataclass(frozen=True)
class Run:
    method: str    # agent.algorithm
    profile: str   # "paper": deploy/config/paper/; "ours": deploy/config/
    objects: int   # N: objects per scene (Algorithm 1's maximum when alg1)
    seed: int      # the world seed (default.yaml seed)
    alg1: bool     # cluster.yaml algorithm1
    extra: bool    # reward.extra

    @property
    def id(self):
        return (f"{self.method}_{self.profile}_n{self.objects}"
                f"_{'alg1' if self.alg1 else 'noalg1'}_{'er' if self.extra else 'noer'}"
                f"_s{self.seed}")

    @property
    def targets(self):
        return round(self.objects / 3)

    @property
    def suites(self):
        return (f"r{self.objects}", f"c{self.objects}")

    @property
    def label(self):
        name = METHOD_NAMES[self.method]
        if self.method == "ours":
            name += " (paper profile)" if self.profile == "paper" else " (our defaults)"
        return name


def seeds_for(objects, seeds, seeds_small):
    """Seeds at nine objects (where the paper's headline lives) and below."""
    return range(1, (seeds if objects == 9 else seeds_small) + 1)


def table1_runs(seeds, seeds_small, counts=(3, 6, 9)):
    runs = []
    for n in counts:
        for s in seeds_for(n, seeds, seeds_small):
            runs += [Run(m, "paper", n, s, False, True) for m in BASELINES]
            runs += [Run("ours", p, n, s, True, True) for p in PROFILES]
    return runs


def table2_runs(seeds):
    return [Run("ours", p, 9, s, alg1, extra)
            for p in PROFILES for s in range(1, seeds + 1)
            for alg1 in (False, True) for extra in (False, True)]


def plan(tables, seeds=2, seeds_small=1):
    """The runs the tables need, each once, in training order: by profile
    (the paper's first), then object count (nine first: the headline), then
    seed, so that runs sharing a demonstration file follow each other."""
    runs = []
    if "table1" in tables:
        runs += table1_runs(seeds, seeds_small)
    if "fig4" in tables and "table1" not in tables:
        runs += table1_runs(seeds, seeds_small, counts=(6,))
    if "table3" in tables and "table1" not in tables:
        runs += table1_runs(seeds, seeds_small, counts=(9,))
    if "table2" in tables:
        runs += table2_runs(seeds)
    unique = list(dict.fromkeys(runs))
    order = {m: i for i, m in enumerate(("ours",) + BASELINES)}
    unique.sort(key=lambda r: (PROFILES.index(r.profile), -r.objects, r.seed,
                               not r.alg1, order[r.method], not r.extra))
    return unique
