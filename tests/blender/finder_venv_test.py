"""The add-on finds meo in a venv beside it with no preference and no environment variable
(bindings/blender/meo_blender/finder.py), inside Blender:

  blender -b --factory-startup --python tests/blender/finder_venv_test.py -- --addon bindings/blender/meo_blender \
      --package bindings/python/meo --work DIR

The add-on is copied to DIR/addons/meo_blender and the package linked as
DIR/addons/venv/lib/python3.X/site-packages/meo (what `python3 -m venv venv` and a pip install
there make); MEO_LIBRARY names the library, as a pip install's bundled copy would."""
import argparse
import os
import shutil
import sys

import addon_utils

argv = sys.argv[sys.argv.index("--") + 1:]
ap = argparse.ArgumentParser()
ap.add_argument("--addon", required=True)
ap.add_argument("--package", required=True)
ap.add_argument("--work", required=True)
args = ap.parse_args(argv)

addons = os.path.join(args.work, "addons")
shutil.copytree(args.addon, os.path.join(addons, "meo_blender"))
site = os.path.join(addons, "venv", "lib", "python%d.%d" % sys.version_info[:2], "site-packages")
os.makedirs(site)
os.symlink(os.path.abspath(args.package), os.path.join(site, "meo"))
assert "MEO_PYTHONPATH" not in os.environ and "PYTHONPATH" not in os.environ
sys.path.insert(0, addons)
assert addon_utils.enable("meo_blender", default_set=True, handle_error=None) is not None
from meo_blender import finder  # noqa: E402

try:
    import meo  # noqa: F401
    print("FAIL meo is importable before the add-on looks (the test proves nothing)")
    sys.exit(1)
except ImportError:
    pass
sys.modules.pop("meo", None)
m = finder.get("", "")
where = os.path.realpath(os.path.dirname(m.__file__))
ok = where == os.path.realpath(args.package) and m.version()
print(("ok   " if ok else "FAIL ") + "the add-on found meo %s in the venv beside it (%s)" % (m.version(), site))
print("finder venv test: ok" if ok else "finder venv test: FAILED")
sys.exit(0 if ok else 1)
