// Minimal stand-in for the LAMMPS PLUGIN package, for LAMMPS builds (like
// Debian 12's) that lack it.  C linkage so it can be called through ctypes.
#ifndef LMP_PLUGIN_LOADER_H
#define LMP_PLUGIN_LOADER_H

#ifdef __cplusplus
extern "C" {
#endif

// dlopen() the shared object, call its lammpsplugin_init() and insert the styles it
// registers (pair, fix, compute, command) into the style maps of this LAMMPS
// instance.  lmp is a LAMMPS_NS::LAMMPS* (the handle of lammps_open(), or the
// pointer of the python module's lammps.lmp).  Must be called on every MPI rank.
// Returns the number of styles registered, or -1 on error (message on stderr).
int lmp_plugin_load(void *lmp, const char *path);

// Adds an input-script command "plugin" to this LAMMPS instance:
//   plugin load <file.so>    plugin list
// so input scripts can use the same syntax as LAMMPS builds with the PLUGIN package.
void lmp_plugin_enable_command(void *lmp);

#ifdef __cplusplus
}
#endif

#endif
