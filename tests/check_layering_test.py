"""scripts/check_layering.py on small trees made here: a layer may include its own headers and
those of the layers it links; an upward or sideways include fails with its file and line.
Run from tests/: python3 -m unittest check_layering_test
"""

import os
import subprocess
import sys
import tempfile
import unittest

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts",
                     "check_layering.py")

# util <- scene <- hr, and a tool above hr that links it.
LAYERS = ("solver/util: solver/util\n"
          "solver/scene: solver/scene solver/util\n"
          "solver/hr: solver/hr solver/scene solver/util\n"
          "tool: tool solver/hr solver/scene solver/util\n")


class CheckLayeringTest(unittest.TestCase):
    def run_check(self, files):
        with tempfile.TemporaryDirectory() as root:
            for path, text in files.items():
                os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
                with open(os.path.join(root, path), "w") as f:
                    f.write(text)
            layers = os.path.join(root, "layers.txt")
            with open(layers, "w") as f:
                f.write(LAYERS)
            return subprocess.run([sys.executable, CHECK, layers, root], capture_output=True,
                                  text=True)

    def test_downward_includes_pass(self):
        run = self.run_check({
            "solver/util/a.h": "#pragma once\n",
            "solver/scene/b.h": '#include "solver/util/a.h"\n#include <vector>\n',
            "solver/hr/c.cpp": '#include "solver/hr/c.h"\n#include "solver/scene/b.h"\n',
            "tool/main.cpp": '#include "solver/hr/c.h"\n',
        })
        self.assertEqual(run.returncode, 0, run.stdout)
        self.assertIn("0 include(s) against the layering", run.stdout)

    def test_upward_include_fails_naming_file_and_line(self):
        run = self.run_check({
            "solver/util/a.h": "#pragma once\n",
            "solver/scene/b.cpp": '#include "solver/util/a.h"\n  #  include "solver/hr/c.h"\n',
        })
        self.assertEqual(run.returncode, 1)
        self.assertIn("solver/scene/b.cpp:2: includes solver/hr/c.h", run.stdout)
        self.assertIn("1 include(s) against the layering", run.stdout)

    def test_include_of_a_layer_above_through_no_link_fails(self):
        # hr does not link the tool that sits above it.
        run = self.run_check({"solver/hr/c.h": '#include "tool/main.h"\n'})
        self.assertEqual(run.returncode, 1)
        self.assertIn("solver/hr/c.h:1: includes tool/main.h (tool)", run.stdout)

    def test_system_and_unknown_headers_are_not_the_check_s(self):
        run = self.run_check({"solver/util/a.cpp": '#include <glm/glm.hpp>\n#include "a.h"\n'})
        self.assertEqual(run.returncode, 0, run.stdout)


if __name__ == "__main__":
    unittest.main()
