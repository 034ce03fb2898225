"""Writes the Blender add-on zip (bindings/blender/README.md, "Install"; the CMake target
blender_addon_zip): the add-on folder meo_blender/ with the meo package inside it at
meo_blender/site-packages/meo (where meo_blender/finder.py looks), holding libmeo.so, its modules
libmeo_*.so (debug info stripped) and the shipped model, laid out as a pip install bundles them
(bindings/python/setup.py). Blender's "Install..." from the zip is then all a user needs: no
build, no venv, no environment variable.
Usage: make_addon_zip.py REPO LIB_DIR OUT.zip"""
import pathlib
import shutil
import subprocess
import sys
import tempfile
import zipfile

repo, lib_dir, out = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
if not (lib_dir / "libmeo.so").is_file():
    sys.exit("make_addon_zip: no libmeo.so in %s (build the target meo first)" % lib_dir)
skip = shutil.ignore_patterns("__pycache__", "*.pyc")
with tempfile.TemporaryDirectory() as tmp:
    stage = pathlib.Path(tmp) / "meo_blender"
    shutil.copytree(repo / "bindings" / "blender" / "meo_blender", stage, ignore=skip)
    package = stage / "site-packages" / "meo"
    shutil.copytree(repo / "bindings" / "python" / "meo", package, ignore=skip)
    (package / "lib").mkdir(exist_ok=True)
    for lib in [lib_dir / "libmeo.so"] + sorted(lib_dir.glob("libmeo_*.so")):
        target = package / "lib" / lib.name
        shutil.copyfile(lib.resolve(), target)
        target.chmod(0o755)
        if shutil.which("strip"):
            subprocess.run(["strip", "--strip-debug", str(target)], check=True)
    models = package / "share" / "meo" / "models"
    models.mkdir(parents=True)
    for model in sorted(list((repo / "models").glob("*.pt")) + list((repo / "models").glob("*.json"))):
        shutil.copyfile(model, models / model.name)
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_suffix(".zip.part")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for path in sorted(stage.rglob("*")):
            if path.is_file():
                z.write(path, path.relative_to(stage.parent).as_posix())
    partial.replace(out)
print("make_addon_zip: wrote %s (%.1f MB)" % (out, out.stat().st_size / 1e6))
