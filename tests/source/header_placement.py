"""Each header's functions are defined in the source file of the same name: a function declared
in X.hpp (free, or a member defined out of line) is defined in X.cpp or in a part of it, X_*.cpp
(e.g. box_qp3_interior.cpp, node_sweep_avx2.cpp). The registries below are the exceptions by
design: one header that lists functions each defined in its own file.

usage: header_placement.py SOURCE_DIR   (needs Universal Ctags, scripts/setup.sh)"""
import collections
import pathlib
import shutil
import subprocess
import sys

DIRECTORIES = ["libmodopt", "allocation", "integrators", "simulation", "search", "experiment", "design",
               "distributed", "cli", "python", "benchmarks", "ground_truth"]
# header -> why its functions live elsewhere
REGISTRIES = {
    "cli/commands.hpp": "one register_X per subcommand, each in its cmd_X.cpp",
    "cli/search_world.hpp": "run_search_world in search_world_local.cpp or search_world_mpi.cpp, as MPI is off or on",
    "python/bindings.hpp": "one bind_X per area, each in its bind_X.cpp",
}


def tags(files, kinds):
    """(name, scope, file, line) of each tag of `kinds` (ctags' C++ kinds: p prototypes, f functions)."""
    if not files:
        return []
    done = subprocess.run(["ctags", "-x", "--language-force=c++", f"--c++-kinds={kinds}", "--_xformat=%N\t%F\t%n\t%s",
                           *map(str, files)], capture_output=True, text=True, check=True)
    return [tuple(line.split("\t")) for line in done.stdout.splitlines()]


def belongs(header_stem, source_stem):
    return source_stem == header_stem or source_stem.startswith(header_stem + "_")


def main():
    source = pathlib.Path(sys.argv[1])
    if not shutil.which("ctags"):
        sys.exit("header_placement: needs Universal Ctags (Debian package universal-ctags; scripts/setup.sh)")
    problems, headers = [], 0
    for directory in DIRECTORIES:
        root = source / directory
        hpp, cpp = sorted(root.rglob("*.hpp")), sorted(root.rglob("*.cpp"))
        defined = collections.defaultdict(set)  # (scope's last part, name) -> source stems
        for name, path, _, scope in tags(cpp, "f"):
            defined[(scope.split("::")[-1], name)].add(pathlib.Path(path).stem)
        for header in hpp:
            relative = str(header.relative_to(source))
            if relative in REGISTRIES:
                continue
            headers += 1
            lines = header.read_text().splitlines()
            for name, path, line, scope in tags([header], "p"):
                text = lines[int(line) - 1]
                if any(mark in text for mark in ("= 0;", "= default", "= delete")):
                    continue
                where = defined.get((scope.split("::")[-1], name), set())
                if where and not any(belongs(header.stem, stem) for stem in where):
                    problems.append(f"{relative}:{line}: {scope + '::' if scope else ''}{name} is defined in "
                                    f"{', '.join(sorted(s + '.cpp' for s in where))}, not {header.stem}.cpp")
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print(f"header placement: ok ({headers} headers; {len(REGISTRIES)} registries by design)")


if __name__ == "__main__":
    main()
