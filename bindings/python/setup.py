"""Build step of the meo package (the metadata is in pyproject.toml).

At build time the built C library is copied into the package, so `import meo` needs no
PYTHONPATH or MEO_LIBRARY:
  meo/lib/libmeo.so (+ the modules libmeo_*.so beside it, when the build has them),
  meo/share/meo/models/*.pt, *.json (the repository's shipped model),
the same layout as an install prefix, so the library finds the model from its own location
(lib/../share/meo/models). The library is taken from $MEO_BUILD_DIR, else ../../build (the
repository's build folder), searching lib/ then capi/ in it; the build fails when none is found.
The bundled copies are stripped of debug info (MEO_STRIP=0 keeps it).
"""
import os
import pathlib
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py

try:
    from wheel.bdist_wheel import bdist_wheel
except ImportError:  # pragma: no cover - wheel is needed for pip builds anyway
    bdist_wheel = None

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]


def find_library_dir() -> pathlib.Path:
    env = os.environ.get("MEO_BUILD_DIR")
    build = pathlib.Path(env).resolve() if env else REPO / "build"
    tried = []
    for sub in ("lib", "capi"):
        candidate = build / sub
        tried.append(str(candidate / "libmeo.so"))
        if (candidate / "libmeo.so").is_file():
            return candidate
    origin = "$MEO_BUILD_DIR" if env else "the default ../../build (set MEO_BUILD_DIR to another build folder)"
    raise SystemExit(
        "meo: no built libmeo.so to bundle; looked for " + ", ".join(tried) + f" (from {origin}). "
        "Build it first: cmake -S . -B build && cmake --build build --target meo_modules")


class BuildWithLibrary(build_py):
    """build_py that also copies libmeo.so, its modules and the shipped model into the package."""

    def run(self) -> None:
        super().run()
        lib_dir = find_library_dir()
        package = pathlib.Path(self.build_lib) / "meo"
        dest_lib = package / "lib"
        dest_lib.mkdir(parents=True, exist_ok=True)
        for stale in dest_lib.glob("libmeo*.so"):  # from an earlier build with other modules
            stale.unlink()
        # The CLI modules (libmeo_cli_*.so) belong to the meo program, which the package does not ship.
        libraries = [lib_dir / "libmeo.so"] + sorted(
            p for p in lib_dir.glob("libmeo_*.so") if p.is_file() and not p.name.startswith("libmeo_cli_"))
        for path in libraries:
            # The real file (libmeo.so may be a symlink to a versioned name): one plain copy.
            target = dest_lib / path.name
            shutil.copyfile(path.resolve(), target)
            os.chmod(target, 0o755)
            # Debug info is most of a RelWithDebInfo build (69 of 70 MB); MEO_STRIP=0 keeps it.
            stripped = os.environ.get("MEO_STRIP", "1") != "0" and shutil.which("strip") is not None
            if stripped:
                subprocess.run(["strip", "--strip-debug", str(target)], check=True)
            print(f"meo: bundled {path.resolve()} as meo/lib/{path.name}{' (debug info stripped)' if stripped else ''}")
        models = REPO / "models"
        dest_models = package / "share" / "meo" / "models"
        dest_models.mkdir(parents=True, exist_ok=True)
        shipped = sorted(list(models.glob("*.pt")) + list(models.glob("*.json")))
        for path in shipped:
            shutil.copyfile(path, dest_models / path.name)
        print(f"meo: bundled {len(shipped)} model files from {models} as meo/share/meo/models")


cmdclass = {"build_py": BuildWithLibrary}

if bdist_wheel is not None:
    class PlatformWheel(bdist_wheel):
        """The wheel holds a native library: tag it for this platform, any Python 3 (ctypes, no ABI)."""

        def finalize_options(self) -> None:
            super().finalize_options()
            self.root_is_pure = False

        def get_tag(self):  # type: ignore[no-untyped-def]
            _python, _abi, plat = super().get_tag()
            return "py3", "none", plat

    cmdclass["bdist_wheel"] = PlatformWheel

setup(cmdclass=cmdclass)
