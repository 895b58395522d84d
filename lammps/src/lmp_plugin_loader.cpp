// The plugin loader for LAMMPS builds without the PLUGIN package (written for microimpact,
// following the calling convention of LAMMPS's own plugin command): lmp_plugin_loader.h.
#include "lmp_plugin_loader.h"

#include "command.h"        // not in liblammps-dev
#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "lammpsplugin.h"   // not in liblammps-dev
#include "modify.h"
#include "utils.h"

#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

struct Loaded {
  std::string style, name, info, file;
};
std::vector<Loaded> loaded;    // per process (all LAMMPS instances)
std::string current_file;

void register_style(lammpsplugin_t *p, void *ptr)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  if (!p) return;
  const std::string style = p->style;
  bool ok = true;
  if (style == "pair") {
    (*lmp->force->pair_map)[p->name] = reinterpret_cast<Force::PairCreator>(p->creator.v1);
  } else if (style == "fix") {
    (*lmp->modify->fix_map)[p->name] = reinterpret_cast<Modify::FixCreator>(p->creator.v2);
  } else if (style == "compute") {
    (*lmp->modify->compute_map)[p->name] =
        reinterpret_cast<Modify::ComputeCreator>(p->creator.v2);
  } else if (style == "command") {
    (*lmp->input->command_map)[p->name] =
        reinterpret_cast<Input::CommandCreator>(p->creator.v1);
  } else {
    ok = false;
  }
  if (lmp->comm->me == 0) {
    if (ok)
      utils::logmesg(lmp, "Loaded plugin {} style {}: {} by {}{}\n", p->style, p->name, p->info,
                     p->author,
                     (p->version && strcmp(p->version, lmp->version) != 0)
                         ? fmt::format(" (built for {}, running {})", p->version, lmp->version)
                         : std::string());
    else
      utils::logmesg(lmp, "Ignoring plugin {} of unsupported style {}\n", p->name, p->style);
  }
  if (ok) loaded.push_back({p->style, p->name, p->info ? p->info : "", current_file});
}

int load(LAMMPS *lmp, const char *path)
{
  dlerror();
  void *dso = dlopen(path, RTLD_NOW | RTLD_GLOBAL);
  if (!dso) {
    fprintf(stderr, "lmp_plugin_load: dlopen(%s) failed: %s\n", path, dlerror());
    return -1;
  }
  dlerror();
  auto init = reinterpret_cast<lammpsplugin_initfunc>(dlsym(dso, "lammpsplugin_init"));
  if (!init) {
    fprintf(stderr, "lmp_plugin_load: no lammpsplugin_init in %s: %s\n", path, dlerror());
    return -1;
  }
  const size_t before = loaded.size();
  current_file = path;
  init(lmp, dso, reinterpret_cast<void *>(&register_style));
  // never dlclose(): objects created from the plugin live as long as the LAMMPS instance
  return static_cast<int>(loaded.size() - before);
}

class PluginCommand : public Command {
 public:
  explicit PluginCommand(LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override
  {
    if (narg < 1) error->all(FLERR, "Illegal plugin command");
    if (strcmp(arg[0], "load") == 0) {
      if (narg < 2) error->all(FLERR, "Illegal plugin load command");
      for (int i = 1; i < narg; i++)
        if (load(lmp, arg[i]) < 0) error->all(FLERR, "plugin load of {} failed", arg[i]);
    } else if (strcmp(arg[0], "list") == 0) {
      if (comm->me == 0) {
        utils::logmesg(lmp, "Currently loaded plugins\n");
        int n = 0;
        for (const auto &p : loaded)
          utils::logmesg(lmp, "{:4}: {} style plugin {} ({})\n", ++n, p.style, p.name, p.file);
      }
    } else {
      error->all(FLERR, "plugin: only 'load' and 'list' are supported by this loader");
    }
  }
  static Command *creator(LAMMPS *lmp) { return new PluginCommand(lmp); }
};

}    // namespace

extern "C" int lmp_plugin_load(void *lmp, const char *path)
{
  if (!lmp || !path) return -1;
  return load(static_cast<LAMMPS *>(lmp), path);
}

extern "C" void lmp_plugin_enable_command(void *lmp)
{
  if (!lmp) return;
  auto l = static_cast<LAMMPS *>(lmp);
  (*l->input->command_map)["plugin"] = &PluginCommand::creator;
}
