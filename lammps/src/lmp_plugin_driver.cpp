// lmp_microimpact: Debian's LAMMPS library (no PLUGIN package) as `lmp`, with
// pair_style microimpact loaded before the input script runs and the `plugin` command
// (load, list) available in input scripts.
//
//   mpirun -np N lmp_microimpact [-plugin FILE.so]... [the options of lmp, e.g. -in in.x]
//
// Without -plugin it loads microimpactplugin.so from its own directory. Since LAMMPS
// rebuilds its style tables at `clear`, an input script that uses `clear` says `plugin
// load FILE.so` again after it.
#include <mpi.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "input.h"
#include "lammps.h"
#include "lmp_plugin_loader.h"

namespace {

std::string plugin_beside_executable() {
    char path[PATH_MAX] = {};
    const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
    std::string exe = n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string();
    return exe.substr(0, exe.rfind('/') + 1) + "microimpactplugin.so";
}

}  // namespace

int main(int argc, char** argv) {
    // stdout line by line, as on a terminal: in a pipe it waits in a buffer until exit(), and
    // LAMMPS's error->all calls MPI_Finalize first, which in Open MPI 4.1 crashes now and then
    // (open-mpi/ompi#10117): that lost the banner and the ERROR line (lammps.errors_crash_in_finalize).
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    MPI_Init(&argc, &argv);
    std::vector<char*> args{argv[0]};
    std::vector<std::string> plugins;
    for (int i = 1; i < argc; i++) {
        if (std::strcmp(argv[i], "-plugin") == 0 && i + 1 < argc) plugins.emplace_back(argv[++i]);
        else args.push_back(argv[i]);
    }
    if (plugins.empty()) plugins.push_back(plugin_beside_executable());
    args.push_back(nullptr);

    auto* lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()) - 1, args.data(), MPI_COMM_WORLD);
    lmp_plugin_enable_command(lmp);
    for (const std::string& p : plugins)
        if (lmp_plugin_load(lmp, p.c_str()) < 0) MPI_Abort(MPI_COMM_WORLD, 1);
    lmp->input->file();  // the -in file, or stdin
    delete lmp;
    MPI_Finalize();
    return 0;
}
