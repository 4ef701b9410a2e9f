#include "widgets/vtk_texture.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <QImage>
#include <algorithm>
#include <cstring>

#include "core/sensors/camera_frame.h"

namespace cicerone::widgets {

vtkSmartPointer<vtkTexture> makeVtkTexture(const sensors::RgbImage& source, int max_side) {
  QImage scaled;
  const std::uint8_t* pixels = source.pixels.data();
  int width = source.width, height = source.height;
  size_t stride = size_t(width) * 3;
  if (max_side > 0 && std::max(width, height) > max_side) {
    const QImage view(source.pixels.data(), width, height, qsizetype(stride), QImage::Format_RGB888);
    scaled = view.scaled(max_side, max_side, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    pixels = scaled.constBits();
    width = scaled.width();
    height = scaled.height();
    stride = size_t(scaled.bytesPerLine());
  }
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfComponents(3);
  scalars->SetNumberOfTuples(vtkIdType(width) * height);
  // RgbImage rows run top to bottom, VTK images bottom to top.
  const size_t row_bytes = size_t(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(scalars->GetPointer(vtkIdType(y) * vtkIdType(row_bytes)), pixels + size_t(height - 1 - y) * stride,
                row_bytes);
  vtkNew<vtkImageData> data;
  data->SetDimensions(width, height, 1);
  data->GetPointData()->SetScalars(scalars);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(data);
  texture->InterpolateOn();
  texture->MipmapOn();  // walls are seen at grazing angles from afar
  // VTK's default 4x anisotropic filtering doubled the museum's frame time on the software
  // renderer (10.8 → 7.1 ms per frame at 900×600); trilinear mipmaps alone keep walls calm.
  texture->SetMaximumAnisotropicFiltering(1.0f);
  texture->RepeatOff();
  texture->EdgeClampOn();
  return texture;
}

}  // namespace cicerone::widgets
