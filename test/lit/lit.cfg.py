# lit configuration for ocepp's tests. Tool paths come from lit.site.cfg.py,
# written by CMake at configure time.
import os
import lit.formats

config.name = "ocepp"
config.test_format = lit.formats.ShTest(execute_external=False)
config.suffixes = [".oce", ".test"]
config.excludes = ["Inputs"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(config.oce_obj_root, "test", "lit")

# Only what the tests need; keep the environment small and predictable.
config.environment["LC_ALL"] = "C"
config.environment.pop("OCEPP_RESOURCE_DIR", None)

config.substitutions.append(("%ocepp", config.ocepp))
config.substitutions.append(("%FileCheck", config.filecheck))
config.substitutions.append(("%not", config.not_tool))
config.substitutions.append(("%cxx", (config.cxx + " " + config.cxx_flags).strip()))
config.substitutions.append(("%clangxx", config.clangxx))
config.substitutions.append(("%python", config.python))
config.substitutions.append(("%oce_include", config.oce_include))
# The generated headers: oce/Version.h and the stdlib (oce/stdlib/*.h).
config.substitutions.append(("%oce_build_include", config.oce_build_include))
config.substitutions.append(("%eigen_include", config.eigen_include))
config.substitutions.append(("%resource_dir", config.resource_dir))
# %kernel_segv: for the test of what ocepp says when the kernel stops its
# compiling process on a stack overflow. In an OCE_SANITIZE build ASan's SEGV
# handler would instead report the overflow and abort (signal 6); this leaves
# SIGSEGV to the kernel, as in every other build, and keeps the rest of
# ASAN_OPTIONS. Elsewhere ASAN_OPTIONS is read by nothing.
_asan = os.environ.get("ASAN_OPTIONS", "")
config.substitutions.append(
    ("%kernel_segv", "env ASAN_OPTIONS=" + (_asan + ":" if _asan else "") + "handle_segv=0"))

# Graphviz, when installed, checks that --emit=dot writes what it reads.
import shutil
_dot = shutil.which("dot")
if _dot:
    config.available_features.add("graphviz")
    config.substitutions.append(("%dot", _dot))
