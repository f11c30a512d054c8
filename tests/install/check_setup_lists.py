"""scripts/setup.sh --minimal is a subset of the default list and holds every package that the
build requires when tests, benchmarks and MPI are off: each modopt_require(... PACKAGE) of the CMake
files outside an if() on MODOPT_BUILD_TESTS or MODOPT_MPI, each "Debian package 'X'" that a
FATAL_ERROR names for the Python module, and what pip install . needs (docs/dependencies.md).

usage: check_setup_lists.py SOURCE_DIR"""
import pathlib
import re
import subprocess
import sys

OPTIONAL = re.compile(r"MODOPT_BUILD_TESTS|MODOPT_MPI|MODOPT_BUILD_BENCHMARKS")
PIP = {"python3-venv", "python3-pip", "python3-setuptools", "python3-numpy"}


def setup_list(source, *options):
    done = subprocess.run(["bash", str(source / "scripts" / "setup.sh"), *options, "--list"],
                          capture_output=True, text=True, check=True)
    packages = done.stdout.split()
    assert len(packages) == len(set(packages)), f"duplicates in setup.sh {options}: {packages}"
    return set(packages)


def required_by_cmake(path):
    """Packages named by modopt_require and FATAL_ERROR messages, unless under an optional if()."""
    required, conditions = set(), []
    for line in path.read_text().splitlines():
        code = line.split("#", 1)[0].strip()
        if re.match(r"(if|elseif|else)\s*\(", code):
            if not code.startswith("if"):
                conditions.pop()
            conditions.append(code)
        elif re.match(r"endif\s*\(", code):
            conditions.pop()
        if any(OPTIONAL.search(c) for c in conditions):
            continue
        match = re.match(r"modopt_require\(\s*\S+\s+\"[^\"]*\"\s+(\S+?)\)", code)
        if match:
            required.add(match.group(1))
        required.update(re.findall(r"Debian package '([^'$]+)'", code))  # not the macro's ${package}
    return required


def main():
    source = pathlib.Path(sys.argv[1])
    full, minimal = setup_list(source), setup_list(source, "--minimal")
    assert minimal < full, f"--minimal has packages the default lacks: {sorted(minimal - full)}"
    files = [source / "CMakeLists.txt", source / "cmake" / "ModoptDependencies.cmake", source / "python" / "CMakeLists.txt"]
    required = set().union(*(required_by_cmake(f) for f in files)) | PIP
    for expected in ["libeigen3-dev", "coinor-libipopt-dev", "libcli11-dev", "python3-pybind11"]:
        assert expected in required, f"the parser missed {expected} in {required}"  # the parser itself
    assert "libboost-test-dev" not in required, "Boost.Test is only for MODOPT_BUILD_TESTS"
    missing = required - minimal
    assert not missing, f"setup.sh --minimal lacks packages the build requires: {sorted(missing)}"
    print(f"setup lists: ok ({len(minimal)} minimal of {len(full)}; the build requires {len(required)})")


if __name__ == "__main__":
    main()
