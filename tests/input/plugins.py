"""Every plugin registered in source/ is reachable from the fracas driver: each scene, material,
RVE and time integrator named by a FRACAS_REGISTER_* macro is listed by `fracas --help` or
accepted by `fracas --print-parameters`. (A link-order change once dropped libfracas_dem from the
driver, and with it the 'dem laboratory' scene, without any other test noticing.)"""
import glob
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

pattern = re.compile(r'FRACAS_REGISTER_(SCENE|MESH_SCENE|MATERIAL|TIME_INTEGRATOR|RVE)\s*\(\s*[^,]+,\s*"([^"]+)"', re.S)
registered = {}
for path in glob.glob(os.path.join(ROOT, "source", "**", "*.cc"), recursive=True):
    for kind, name in pattern.findall(open(path, encoding="utf-8").read()):
        registered.setdefault(kind, set()).add(name)

help_text = subprocess.run([FRACAS, "--help"], capture_output=True, text=True, cwd=ROOT).stdout
params = subprocess.run([FRACAS, "--print-parameters"], capture_output=True, text=True, cwd=ROOT)
listed = set(m.group(1) for m in re.finditer(r"^  ([^:\n]+):", help_text, re.M))

check(len(registered.get("SCENE", ())) + len(registered.get("MESH_SCENE", ())) >= 10,
      "scenes found in source/: %s" % sorted(registered.get("SCENE", set()) | registered.get("MESH_SCENE", set())))
for kind in ("SCENE", "MESH_SCENE", "MATERIAL", "TIME_INTEGRATOR"):
    for name in sorted(registered.get(kind, ())):
        check(name in listed, "%s '%s' is listed by fracas --help" % (kind.lower(), name))
# RVEs are not in --help; their parameter subsections are (Material model/Rve-driven/...).
check(params.returncode == 0, "fracas --print-parameters runs (rc=%d)" % params.returncode)
for name in sorted(registered.get("RVE", ())):
    section = name[0].upper() + name[1:]
    check(re.search(r"^\s*subsection " + re.escape(section) + r"\s*$", params.stdout, re.M) is not None,
          "RVE '%s' has its subsection in fracas --print-parameters" % name)
finish()
