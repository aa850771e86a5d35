"""The shell commands of a Markdown tutorial: the fenced ```bash blocks between the lines
'<!-- tutorial-begin -->' and '<!-- tutorial-end -->', in order.

A ```bash block whose opening fence follows the line '<!-- tutorial: not run -->' (blank lines
between are allowed) is shown to readers only, like blocks of any other language (```text, ```sh,
a bare ```). Fences may be indented by up to three spaces and use three or more backticks; a block
ends at a fence of at least as many backticks with nothing after it (CommonMark)."""

import re
import shlex
from dataclasses import dataclass

BEGIN_MARKER = "<!-- tutorial-begin -->"
END_MARKER = "<!-- tutorial-end -->"
SKIP_MARKER = "<!-- tutorial: not run -->"

_OPENING = re.compile(r"^ {0,3}(`{3,})\s*([^`\s]*)[^`]*$")


class TutorialError(Exception):
  """The document has no usable tutorial section (markers, fences)."""


@dataclass
class Block:
  line: int  # 1-based line of the opening fence in the document
  language: str  # the first word of the info string, '' for a bare fence
  code: str  # the lines between the fences, each ending in '\n'
  run: bool  # a bash block without the skip marker


def tutorialSection(text, name="document"):
  """(first line number, lines) strictly between the markers; each marker must appear exactly once,
  alone on its line, begin before end."""
  lines = text.splitlines()
  begins = [i for i, line in enumerate(lines) if line.strip() == BEGIN_MARKER]
  ends = [i for i, line in enumerate(lines) if line.strip() == END_MARKER]
  if len(begins) != 1 or len(ends) != 1:
    raise TutorialError(f"{name}: expected one line '{BEGIN_MARKER}' and one line '{END_MARKER}', "
                        f"found {len(begins)} and {len(ends)}")
  if ends[0] < begins[0]:
    raise TutorialError(f"{name}:{ends[0] + 1}: '{END_MARKER}' comes before '{BEGIN_MARKER}' "
                        f"(line {begins[0] + 1})")
  return begins[0] + 2, lines[begins[0] + 1:ends[0]]


def _isClosing(line, fence):
  stripped = line.strip()
  return (len(line) - len(line.lstrip(" ")) <= 3 and stripped.startswith(fence)
          and set(stripped) == {"`"})


def blocks(text, name="document"):
  """Every fenced block of the tutorial section, in order (see the module comment)."""
  firstLine, lines = tutorialSection(text, name)
  found = []
  skipNext = False
  i = 0
  while i < len(lines):
    line = lines[i]
    opening = _OPENING.match(line)
    if not opening:
      if line.strip() == SKIP_MARKER:
        skipNext = True
      elif line.strip():
        skipNext = False
      i += 1
      continue
    fence, language = opening.group(1), opening.group(2).lower()
    start = i
    i += 1
    body = []
    while i < len(lines) and not _isClosing(lines[i], fence):
      body.append(lines[i] + "\n")
      i += 1
    if i == len(lines):
      raise TutorialError(f"{name}:{firstLine + start}: code block not closed before '{END_MARKER}'")
    found.append(Block(firstLine + start, language, "".join(body), language == "bash" and not skipNext))
    skipNext = False
    i += 1
  return found


def script(found, name="document"):
  """A bash script running the blocks to run in order, each announced with its line number, so that
  a failure names the block; the first failing command stops it (bash -euo pipefail)."""
  parts = ["set -euo pipefail\n"]
  for block in found:
    if block.run:
      parts.append(f"echo {shlex.quote(f'==> {name}:{block.line}')}\n")
      parts.append(block.code)
  return "".join(parts)
