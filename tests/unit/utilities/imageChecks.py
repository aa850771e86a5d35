"""Image properties the utility tests check: size, 'not blank', pixels near a colour (PIL + numpy)."""

import numpy as np
from PIL import Image

# A blank (one-colour) image has 1 distinct colour and a grey-level standard deviation of 0. A rendered
# particle snapshot or a line plot has hundreds of colours (anti-aliasing, colour map) and a standard
# deviation of 15-60 grey levels on a white background; these thresholds sit well between the two.
MIN_DISTINCT_COLOURS = 16
MIN_GREY_STD = 8.0  # [grey levels of 0..255]


def pixels(path):
  """H x W x 3 uint8 array of the image."""
  with Image.open(path) as image:
    return np.asarray(image.convert("RGB"))


def size(path):
  with Image.open(path) as image:
    return image.size


def distinctColours(rgb):
  packed = (rgb[..., 0].astype(np.int64) << 16) | (rgb[..., 1].astype(np.int64) << 8) | rgb[..., 2]
  return len(np.unique(packed))


def greyStd(rgb):
  return float(rgb.astype(float).mean(axis=2).std())


def pixelsNear(rgb, colour, tolerance):
  """Number of pixels within 'tolerance' (Euclidean, 0..255 units) of the RGB colour."""
  distance = np.linalg.norm(rgb.astype(float) - np.asarray(colour, dtype=float), axis=2)
  return int((distance <= tolerance).sum())


def assertNotBlank(test, path):
  rgb = pixels(path)
  colours, deviation = distinctColours(rgb), greyStd(rgb)
  test.assertGreater(colours, MIN_DISTINCT_COLOURS, f"{path}: only {colours} distinct colours")
  test.assertGreater(deviation, MIN_GREY_STD, f"{path}: grey-level standard deviation {deviation:.2f}")
