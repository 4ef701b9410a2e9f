#pragma once

#include <vtkSmartPointer.h>

class vtkTexture;

namespace cicerone::sensors {
struct RgbImage;
}

namespace cicerone::widgets {

/// An RGB image as a VTK texture: rows flipped (VTK images run bottom to top), trilinear
/// mipmaps, clamped at the edges. `max_side` > 0 scales a larger image down first (smoothly),
/// so that a 2 mm-per-pixel wall texture does not take a gigabyte of GPU memory.
vtkSmartPointer<vtkTexture> makeVtkTexture(const sensors::RgbImage& image, int max_side = 0);

}  // namespace cicerone::widgets
