#!/usr/bin/python3
"""Tests of tutorialBlocks: which fenced blocks of a Markdown document the tutorial test runs, on
small documents whose blocks are known, and the script it makes from them (run with bash)."""

import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import tutorialBlocks  # noqa: E402
from tutorialBlocks import TutorialError, blocks, script  # noqa: E402

DOCUMENT = """# Title
```bash
echo before the tutorial
```
<!-- tutorial-begin -->
Text.

```bash
echo one
```

```text
not a command
```

<!-- tutorial: not run -->

```bash
paraview case.pvd
```

````bash
echo two
```
echo still two
````
  ```sh
  echo shown only
  ```
```
bare fence
```
<!-- tutorial-end -->
```bash
echo after the tutorial
```
"""


class BlocksTest(unittest.TestCase):

  def test_blocksBetweenTheMarkersInOrder(self):
    found = blocks(DOCUMENT)
    self.assertEqual([b.language for b in found], ["bash", "text", "bash", "bash", "sh", ""])
    self.assertEqual([b.line for b in found], [8, 12, 18, 22, 27, 30])

  def test_onlyBashBlocksWithoutTheMarkerRun(self):
    run = [b.code for b in blocks(DOCUMENT) if b.run]
    # The skip marker, with a blank line before the fence, stops 'paraview'; a longer fence keeps
    # a shorter one inside the block.
    self.assertEqual(run, ["echo one\n", "echo two\n```\necho still two\n"])

  def test_markerAppliesOnlyToTheNextBlock(self):
    text = ("<!-- tutorial-begin -->\n<!-- tutorial: not run -->\n```bash\nskipped\n```\n"
            "```bash\nrun\n```\n<!-- tutorial-end -->\n")
    self.assertEqual([b.run for b in blocks(text)], [False, True])

  def test_textBetweenMarkerAndFenceCancelsIt(self):
    text = ("<!-- tutorial-begin -->\n<!-- tutorial: not run -->\nSome words.\n```bash\nrun\n```\n"
            "<!-- tutorial-end -->\n")
    self.assertEqual([b.run for b in blocks(text)], [True])

  def test_missingMarker(self):
    with self.assertRaises(TutorialError) as caught:
      blocks("```bash\necho\n```\n<!-- tutorial-end -->\n", "README.md")
    self.assertEqual(str(caught.exception),
                     "README.md: expected one line '<!-- tutorial-begin -->' and one line "
                     "'<!-- tutorial-end -->', found 0 and 1")

  def test_twoBeginMarkers(self):
    with self.assertRaises(TutorialError):
      blocks("<!-- tutorial-begin -->\n<!-- tutorial-begin -->\n<!-- tutorial-end -->\n")

  def test_endBeforeBegin(self):
    with self.assertRaises(TutorialError) as caught:
      blocks("<!-- tutorial-end -->\n<!-- tutorial-begin -->\n", "doc.md")
    self.assertEqual(str(caught.exception),
                     "doc.md:1: '<!-- tutorial-end -->' comes before '<!-- tutorial-begin -->' (line 2)")

  def test_unclosedBlock(self):
    with self.assertRaises(TutorialError) as caught:
      blocks("<!-- tutorial-begin -->\n\n```bash\necho\n<!-- tutorial-end -->\n", "doc.md")
    self.assertEqual(str(caught.exception),
                     "doc.md:3: code block not closed before '<!-- tutorial-end -->'")


class ScriptTest(unittest.TestCase):

  def run_(self, text):
    return subprocess.run(["/bin/bash", "-c", script(blocks(text), "doc.md")], capture_output=True,
                          text=True, stdin=subprocess.DEVNULL)

  def test_blocksShareOneShellAndAreAnnounced(self):
    text = ("<!-- tutorial-begin -->\n```bash\ncd /\nx=5\n```\n```bash\necho \"$x $(pwd)\"\n```\n"
            "<!-- tutorial-end -->\n")
    result = self.run_(text)
    self.assertEqual(result.returncode, 0, result.stderr)
    self.assertEqual(result.stdout, "==> doc.md:2\n==> doc.md:6\n5 /\n")

  def test_failingCommandStopsTheScript(self):
    text = ("<!-- tutorial-begin -->\n```bash\nfalse | true\necho not reached\n```\n"
            "<!-- tutorial-end -->\n")
    result = self.run_(text)  # pipefail: a failure inside a pipeline counts
    self.assertEqual((result.returncode, result.stdout), (1, "==> doc.md:2\n"))

  def test_unsetVariableStopsTheScript(self):
    text = ("<!-- tutorial-begin -->\n```bash\necho $undefinedName\necho not reached\n```\n"
            "<!-- tutorial-end -->\n")
    self.assertNotEqual(self.run_(text).returncode, 0)

  def test_tutorialOfTheRepositoryHasBlocksToRun(self):
    # The document the tutorial test runs (tests/tutorial/CMakeLists.txt), else doc/tutorial.md.
    path = os.environ.get("MLPGR_TUTORIAL_DOC", os.path.join(HERE, "..", "..", "doc", "tutorial.md"))
    with open(path) as stream:
      found = blocks(stream.read(), path)
    self.assertTrue(any(b.run for b in found))
    # The ParaView step needs a display and is not run.
    self.assertTrue(all(not b.run for b in found if "paraview" in b.code))
    self.assertEqual(tutorialBlocks.SKIP_MARKER, "<!-- tutorial: not run -->")


if __name__ == "__main__":
  unittest.main()
