#!/usr/bin/env python3
"""tools/check_layering.py on a tiny CMake project: it must report an upward
include, an include of a target that is not linked, a link cycle and a folder
with two libraries, and pass once they are fixed."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools",
                       "check_layering.py")

RULES = "# Fixture\n\n## Layering rules\n\n```layers\nlow\nmid\nhigh\n```\n"


def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(textwrap.dedent(text))


def make_project(root, low_cc, mid_links, extra_cmake=""):
    write(root, "docs/architecture.md", RULES)
    write(root, "CMakeLists.txt", f"""\
        cmake_minimum_required(VERSION 3.22)
        project(fixture CXX)
        add_library(low STATIC low/low.cc)
        add_library(mid STATIC mid/mid.cc)
        add_library(high STATIC high/high.cc)
        foreach(t low mid high)
          target_include_directories(${{t}} PUBLIC ${{CMAKE_SOURCE_DIR}})
        endforeach()
        target_link_libraries(mid PUBLIC {mid_links})
        target_link_libraries(high PRIVATE mid)
        {extra_cmake}
        """)
    write(root, "low/low.h", "#pragma once\nint Low();\n")
    write(root, "low/low.cc", low_cc)
    write(root, "mid/mid.h", "#pragma once\nint Mid();\n")
    write(root, "mid/mid.cc", '#include "mid/mid.h"\n#include "low/low.h"\nint Mid() { return Low(); }\n')
    write(root, "high/high.h", "#pragma once\nint High();\n")
    write(root, "high/high.cc", '#include "high/high.h"\n#include "mid/mid.h"\nint High() { return Mid(); }\n')
    subprocess.run(["git", "init", "-q", root], check=True)
    subprocess.run(["git", "-C", root, "add", "-A"], check=True)


def check(root):
    build = os.path.join(root, "build")
    subprocess.run(["cmake", "-S", root, "-B", build], check=True, stdout=subprocess.DEVNULL)
    return subprocess.run([sys.executable, CHECKER, "--root", root, build], capture_output=True,
                          text=True)


class CheckLayeringTest(unittest.TestCase):
    def test_reports_each_kind_of_violation(self):
        with tempfile.TemporaryDirectory() as root:
            make_project(root, '#include "low/low.h"\n#include "high/high.h"\nint Low() { return 1; }\n',
                         mid_links="", extra_cmake="add_library(low_extra STATIC low/extra.cc)\n"
                         "target_link_libraries(mid PUBLIC high)")
            write(root, "low/extra.cc", "int Extra() { return 2; }\n")
            subprocess.run(["git", "-C", root, "add", "-A"], check=True)
            result = check(root)
            self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
            out = result.stdout
            self.assertIn("low/low.cc: includes high/high.h (high, layer 2) from low (layer 0): "
                          "not a downward edge", out)
            self.assertIn("mid/mid.cc: includes low/low.h of low, which mid does not link", out)
            self.assertIn("low/: 2 libraries (low, low_extra)", out)
            self.assertIn("target cycle:", out)

    def test_passes_a_clean_project(self):
        with tempfile.TemporaryDirectory() as root:
            make_project(root, '#include "low/low.h"\nint Low() { return 1; }\n', mid_links="low")
            result = check(root)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("check_layering: 0 problems", result.stdout)


if __name__ == "__main__":
    unittest.main()
