// Compiled into every executable that links modopt::allocation (an INTERFACE source; see
// allocation/CMakeLists.txt). Ipopt's MUMPS brings in the system BLAS, which on many machines is
// OpenBLAS. Its library constructor reads OPENBLAS_NUM_THREADS and starts a thread pool when it
// loads, before main. modopt's parallelism is its own (search threads, MPI ranks) and Ipopt calls
// are serialised, so those threads only cost memory; under a memory limit (ulimit -v) the pool's
// shutdown waits forever at exit for a worker whose allocation keeps failing.
// Setting the variable from main is too late, and so is setenv from an executable's
// DT_PREINIT_ARRAY, which runs before every library's initialiser (System V gABI) but whose
// environment libc's own initialiser then resets to the original one. So the preinit function
// re-executes the program with OPENBLAS_NUM_THREADS=1 added, before any library initialiser has
// run, when OpenBLAS is loaded and the variable is unset (an explicit value is kept). If the
// re-execution fails (no /proc), the program goes on as before. Shared objects cannot have a
// .preinit_array: the Python module sets the variable while it loads (python/modopt/__init__.py).
#include <link.h>
#include <unistd.h>
#include <cstring>

namespace {

constexpr char kVariable[] = "OPENBLAS_NUM_THREADS=";

int is_openblas(dl_phdr_info* info, std::size_t, void*) {
  return info->dlpi_name && std::strstr(info->dlpi_name, "openblas") ? 1 : 0;
}

void one_blas_thread(int, char** argv, char** envp) {
  std::size_t count = 0;
  for (; envp[count]; ++count)
    if (std::strncmp(envp[count], kVariable, sizeof kVariable - 1) == 0) return;
  if (!dl_iterate_phdr(is_openblas, nullptr)) return;
  char** env = new char*[count + 2];
  env[0] = const_cast<char*>("OPENBLAS_NUM_THREADS=1");
  std::memcpy(env + 1, envp, count * sizeof *envp);
  env[count + 1] = nullptr;
  execve("/proc/self/exe", argv, env);
  delete[] env;  // not re-executed: OpenBLAS keeps its default pool
}

}  // namespace

__attribute__((section(".preinit_array"), used)) static void (*const modopt_one_blas_thread)(int, char**,
                                                                                             char**) = one_blas_thread;
