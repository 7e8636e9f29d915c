// lab_host: one host's part of a lab file, for deploy/run_host.sh. See --help.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "flatslide/cli.h"
#include "flatslide/app_config.h"
#include "flatslide/lab_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

struct Args {
  std::string lab, host, cluster_out;
};

constexpr const char* kDescription =
    "Reads a lab file (hosts, their addresses and roles; flatslide/lab_config.h,\n"
    "deploy/config/lab.example.yaml) and prints what HOST runs as shell lines\n"
    "(roles=..., actors=N, first_actor=K, domain=D), and writes the cluster file\n"
    "of HOST to --cluster-out: the lab's cluster_config with this host's transport\n"
    "(every host as a peer, its own address to listen on, the lab's discovery\n"
    "and domain). deploy/run_host.sh runs it; errors name file, line and key.";

void declare(cli::Parser& p, Args& a) {
  p.option("--lab", a.lab, "FILE", "the lab file").required();
  p.option("--host", a.host, "NAME", "this host's name in the lab file")
      .shows_default("the short hostname");
  p.option("--cluster-out", a.cluster_out, "FILE", "where this host's cluster file goes").required();
}

std::string short_hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) throw std::runtime_error("gethostname failed");
  const std::string name(buf);
  return name.substr(0, name.find('.'));
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

int run(const Args& a) {
  const LabConfig lab = load_lab_config(a.lab);
  const std::string base = lab.cluster_config.front() == '/'
                               ? lab.cluster_config
                               : repository_root() + "/" + lab.cluster_config;
  const HostPlan plan = plan_host(lab, a.host.empty() ? short_hostname() : a.host,
                                  load_cluster_config(base));
  std::ofstream out(a.cluster_out);
  out << "# lab_host: host " << plan.host->name << " of " << a.lab << "\n"
      << dump_cluster_config(plan.cluster);
  if (!out.flush()) throw std::runtime_error("cannot write " + a.cluster_out);
  std::printf("host=%s\nroles=%s\nactors=%d\nfirst_actor=%d\ndomain=%d\n", plan.host->name.c_str(),
              joined(plan.host->roles).c_str(), plan.host->actors, plan.first_actor,
              plan.cluster.transport.domain_id);
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("lab_host", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
