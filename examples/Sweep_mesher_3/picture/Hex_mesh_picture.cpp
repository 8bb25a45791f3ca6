// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The VTK side of sweep_mesh --picture. No CGAL here: this translation unit only sees plain
// arrays, so VTK's headers and CGAL's never meet.

#include "Hex_mesh_picture.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>

#include <X11/Xlib.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace Sweep_mesher_3_picture {

namespace {

vtkSmartPointer<vtkUnstructuredGrid> make_grid(vtkPoints* points,
                                               const std::vector<std::array<std::size_t, 8>>& hexahedra,
                                               const std::vector<std::size_t>& cells)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(cells.size()));
  vtkIdType ids[8];
  for(std::size_t c : cells)
  {
    for(int j = 0; j < 8; ++j) ids[j] = vtkIdType(hexahedra[c][j]);
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  return grid;
}

// The outer faces with one normal per face: without normals the mapper shades from screen-space
// derivatives, noisy from pixel to pixel (a third larger PNG, and grainy).
vtkSmartPointer<vtkPolyData> outer_faces(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(grid);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(surface->GetOutputPort());
  normals->ComputeCellNormalsOn();
  normals->ComputePointNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOff(); // the boundary faces are already oriented outwards
  normals->Update();
  return normals->GetOutput();
}

// Mean length of the faces' edges, to hide edges that would be too dense to read.
double mean_edge_length(vtkPolyData* faces)
{
  double sum = 0;
  std::size_t count = 0;
  vtkNew<vtkIdList> ids;
  for(vtkIdType c = 0; c < faces->GetNumberOfCells(); ++c)
  {
    faces->GetCellPoints(c, ids);
    for(vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
    {
      double a[3], b[3];
      faces->GetPoint(ids->GetId(j), a);
      faces->GetPoint(ids->GetId((j + 1) % ids->GetNumberOfIds()), b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return count ? sum / double(count) : 0;
}

// Edges shorter than this on screen would turn the faces into a dark blur (and a large PNG).
const double min_edge_pixels = 4;

bool edges_readable(vtkPolyData* faces, vtkCamera* camera, int view_height_pixels)
{
  return mean_edge_length(faces) * view_height_pixels / (2 * camera->GetParallelScale()) >= min_edge_pixels;
}

// Light grey faces with dark element edges: the mesh reads on white paper too.
vtkSmartPointer<vtkActor> surface_actor(vtkPolyData* faces, int edge_width)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(faces);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(0.88, 0.88, 0.88);
  p->SetAmbient(0.45);
  p->SetDiffuse(0.55);
  p->EdgeVisibilityOn();
  p->SetEdgeColor(0.12, 0.12, 0.16);
  p->SetLineWidth(float(edge_width));
  return actor;
}

// An assembly's parts in distinct light colors (a fixed palette, repeated beyond its size).
void color_by_block(vtkActor* actor, const std::vector<std::size_t>& cell_blocks)
{
  static const double palette[][3] = {{0.55, 0.71, 0.90}, {0.97, 0.71, 0.47}, {0.60, 0.85, 0.56}, {0.94, 0.60, 0.62},
                                      {0.77, 0.69, 0.88}, {0.80, 0.68, 0.58}, {0.95, 0.75, 0.88}, {0.85, 0.85, 0.55},
                                      {0.55, 0.85, 0.85}, {0.99, 0.85, 0.45}, {0.70, 0.70, 0.70}, {0.65, 0.80, 0.65}};
  const std::size_t colors = sizeof(palette) / sizeof(palette[0]);
  std::size_t blocks = 1;
  for(std::size_t b : cell_blocks) blocks = std::max(blocks, b);
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(vtkIdType(blocks));
  table->SetTableRange(1, double(blocks));
  for(std::size_t b = 0; b < blocks; ++b)
    table->SetTableValue(vtkIdType(b), palette[b % colors][0], palette[b % colors][1], palette[b % colors][2], 1.0);
  table->Build();
  vtkMapper* mapper = actor->GetMapper();
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUseCellData();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(1, double(blocks));
}

vtkSmartPointer<vtkTextActor> text_actor(const std::string& text, int size, double x, double y, bool top)
{
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  vtkTextProperty* t = actor->GetTextProperty();
  t->SetFontSize(size);
  t->SetColor(0.05, 0.05, 0.05);
  t->SetVerticalJustification(top ? VTK_TEXT_TOP : VTK_TEXT_BOTTOM);
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(x, y);
  return actor;
}

// The part of a view the mesh may fill, in normalized viewport coordinates: the title is above
// and the color bar below.
struct View_region
{
  double left, right, bottom, top;
};

typedef std::array<double, 3> Vector;

Vector operator+(const Vector& a, const Vector& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vector operator-(const Vector& a, const Vector& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vector operator*(double s, const Vector& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector normalized(const Vector& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1 / n) * a : Vector{0, 0, 0};
}

// The isometric-ish direction of both views, from the mesh towards the camera, z up.
const Vector iso_direction = {1, -1, 0.8};

// Parallel view from `from` (towards the camera), fitted exactly to the projected points of the
// region (the bounding sphere that ResetCamera() uses leaves wide margins).
void fit_camera(vtkCamera* camera, vtkPoints* points, const Vector& from, const Vector& view_up, double aspect,
                const View_region& region)
{
  double bounds[6];
  points->GetBounds(bounds);
  const double center[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                            0.5 * (bounds[4] + bounds[5])};
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double d = diagonal > 0 ? diagonal : 1.0;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(center);
  const Vector eye = Vector{center[0], center[1], center[2]} + d * normalized(from);
  camera->SetPosition(eye.data());
  camera->SetViewUp(view_up[0], view_up[1], view_up[2]);
  camera->OrthogonalizeViewUp();

  double direction[3], up[3], right[3];
  camera->GetDirectionOfProjection(direction);
  camera->GetViewUp(up);
  right[0] = direction[1] * up[2] - direction[2] * up[1];
  right[1] = direction[2] * up[0] - direction[0] * up[2];
  right[2] = direction[0] * up[1] - direction[1] * up[0];
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {-lo[0], -lo[1]};
  for(vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double q[2] = {(p[0] - center[0]) * right[0] + (p[1] - center[1]) * right[1] + (p[2] - center[2]) * right[2],
                         (p[0] - center[0]) * up[0] + (p[1] - center[1]) * up[1] + (p[2] - center[2]) * up[2]};
    for(int a = 0; a < 2; ++a) { lo[a] = std::min(lo[a], q[a]); hi[a] = std::max(hi[a], q[a]); }
  }
  const double fit_width = region.right - region.left, fit_height = region.top - region.bottom;
  double scale = std::max(0.5 * (hi[1] - lo[1]) / fit_height, 0.5 * (hi[0] - lo[0]) / (fit_width * aspect));
  if(!(scale > 0)) scale = 0.5 * d;
  // The projected center goes to the region's center, (2c - 1) * scale from the view's center.
  const double shift[2] = {0.5 * (lo[0] + hi[0]) - (region.left + region.right - 1) * scale * aspect,
                           0.5 * (lo[1] + hi[1]) - (region.bottom + region.top - 1) * scale};
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  for(int c = 0; c < 3; ++c)
  {
    const double s = shift[0] * right[c] + shift[1] * up[c];
    focal[c] += s;
    position[c] += s;
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
  camera->SetParallelScale(scale);
}

// A fixed map on [0, 1] so that pictures compare: red for poor cells, blue for near-cubes;
// inverted cells (below 0) get a dark purple of their own.
vtkSmartPointer<vtkLookupTable> scaled_jacobian_colors()
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  table->SetHueRange(0.0, 0.667);
  table->SetSaturationRange(0.85, 0.85);
  table->SetValueRange(1.0, 1.0);
  table->SetTableRange(0.0, 1.0);
  table->SetBelowRangeColor(0.35, 0.0, 0.35, 1.0);
  table->UseBelowRangeColorOn();
  table->Build();
  return table;
}

// VTK reports its errors through events and the output window, not exceptions.
struct Error_catcher
{
  std::string message;
  vtkNew<vtkCallbackCommand> command;
  Error_catcher()
  {
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* self = static_cast<Error_catcher*>(client);
      if(self->message.empty()) self->message = call ? static_cast<const char*>(call) : "VTK error";
    });
  }
};

// A temporary file next to the PNG, renamed over it once complete: readers never see half a
// picture, and a failed render leaves nothing behind.
struct Temporary_png
{
  std::string path;
  explicit Temporary_png(const std::string& target)
  {
    std::vector<char> name(target.begin(), target.end());
    const std::string suffix = ".tmpXXXXXX";
    name.insert(name.end(), suffix.begin(), suffix.end());
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if(fd < 0)
      throw Picture_error("cannot create a temporary file next to " + target + ": " + std::strerror(errno));
    // mkstemp() creates the file for its owner only; a picture gets the usual umask mode.
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    close(fd);
    path = name.data();
  }
  void commit(const std::string& target)
  {
    if(std::rename(path.c_str(), target.c_str()) != 0)
      throw Picture_error("cannot rename " + path + " to " + target + ": " + std::strerror(errno));
    path.clear();
  }
  ~Temporary_png()
  {
    if(!path.empty()) std::remove(path.c_str());
  }
};

} // namespace

// XOpenDisplay() fails cleanly where VTK's own connection would abort.
void check_picture_display()
{
  const char* display = std::getenv("DISPLAY");
  if(display == nullptr || *display == '\0')
    throw Picture_error("no X display for the offscreen renderer: run under xvfb-run -a");
  Display* connection = XOpenDisplay(display);
  if(connection == nullptr)
    throw Picture_error(std::string("cannot open the X display '") + display +
                        "' for the offscreen renderer: run under xvfb-run -a");
  XCloseDisplay(connection);
}

void write_hex_mesh_picture(const std::string& png_filename,
                            const std::vector<std::array<double, 3>>& points,
                            const std::vector<std::array<std::size_t, 8>>& hexahedra,
                            const std::vector<double>& scaled_jacobians,
                            const std::vector<std::size_t>& cell_layers,
                            const Hex_mesh_picture_options& options)
{
  if(hexahedra.empty() || points.empty()) throw Picture_error("no hexahedra to draw");
  if(options.width < 16 || options.height < 16 || options.width > 16384 || options.height > 16384)
    throw Picture_error("picture size out of range: " + std::to_string(options.width) + "x" +
                        std::to_string(options.height));
  if(options.cut && (scaled_jacobians.size() != hexahedra.size() || cell_layers.size() != hexahedra.size()))
    throw Picture_error("the cut view needs one scaled Jacobian and one layer per hexahedron");
  for(const auto& h : hexahedra)
    for(std::size_t v : h)
      if(v >= points.size()) throw Picture_error("a hexahedron refers to a missing point");
  check_picture_display();

  vtkNew<vtkPoints> vtk_points;
  vtk_points->SetDataTypeToDouble();
  vtk_points->SetNumberOfPoints(vtkIdType(points.size()));
  for(std::size_t i = 0; i < points.size(); ++i) vtk_points->SetPoint(vtkIdType(i), points[i].data());

  std::vector<std::size_t> all(hexahedra.size());
  for(std::size_t c = 0; c < all.size(); ++c) all[c] = c;
  const vtkSmartPointer<vtkUnstructuredGrid> whole = make_grid(vtk_points, hexahedra, all);
  if(!options.cell_blocks.empty())
  {
    if(options.cell_blocks.size() != hexahedra.size()) throw Picture_error("the block colors need one block per hexahedron");
    vtkNew<vtkIntArray> blocks;
    blocks->SetName("BlockId");
    blocks->SetNumberOfValues(vtkIdType(hexahedra.size()));
    for(std::size_t c = 0; c < hexahedra.size(); ++c) blocks->SetValue(vtkIdType(c), int(options.cell_blocks[c]));
    whole->GetCellData()->SetScalars(blocks);
  }
  const vtkSmartPointer<vtkPolyData> boundary = outer_faces(whole);

  const int font = std::max(10, options.height / 36);
  const int edge_width = options.height >= 1500 ? 2 : 1;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->SetMultiSamples(0); // depth peeling wants no multisampling
  window->SetAlphaBitPlanes(1);
  window->SetNumberOfLayers(2);

  vtkNew<vtkRenderer> surface_view;
  surface_view->SetBackground(1, 1, 1);
  const vtkSmartPointer<vtkActor> boundary_actor = surface_actor(boundary, edge_width);
  if(!options.cell_blocks.empty()) color_by_block(boundary_actor, options.cell_blocks);
  surface_view->AddActor(boundary_actor);
  window->AddRenderer(surface_view);
  const double view_aspect = (options.cut ? 0.5 : 1.0) * options.width / double(options.height);
  const View_region region = options.cut ? View_region{0.04, 0.96, 0.17, 0.86} : View_region{0.05, 0.95, 0.05, 0.90};
  fit_camera(surface_view->GetActiveCamera(), boundary->GetPoints(), iso_direction, {0, 0, 1}, view_aspect, region);
  const bool boundary_edges = edges_readable(boundary, surface_view->GetActiveCamera(), options.height);
  boundary_actor->GetProperty()->SetEdgeVisibility(boundary_edges);
  const std::string hidden_edges = " (edges hidden, under " + std::to_string(int(min_edge_pixels)) + " px)";

  if(options.cut)
  {
    surface_view->SetViewport(0.0, 0.0, 0.5, 1.0);
    std::size_t m = 0;
    for(std::size_t k : cell_layers) m = std::max(m, k + 1);
    const std::size_t middle = m / 2;
    std::vector<std::size_t> layer_cells;
    for(std::size_t c = 0; c < hexahedra.size(); ++c)
      if(cell_layers[c] == middle) layer_cells.push_back(c);
    if(layer_cells.empty()) throw Picture_error("no hexahedra in the middle layer " + std::to_string(middle));
    const vtkSmartPointer<vtkUnstructuredGrid> layer = make_grid(vtk_points, hexahedra, layer_cells);
    vtkNew<vtkDoubleArray> sj;
    sj->SetName("scaled_jacobian");
    sj->SetNumberOfValues(vtkIdType(layer_cells.size()));
    for(std::size_t i = 0; i < layer_cells.size(); ++i) sj->SetValue(vtkIdType(i), scaled_jacobians[layer_cells[i]]);
    layer->GetCellData()->SetScalars(sj);

    const vtkSmartPointer<vtkLookupTable> colors = scaled_jacobian_colors();
    vtkNew<vtkPolyDataMapper> layer_mapper;
    const vtkSmartPointer<vtkPolyData> layer_faces = outer_faces(layer);
    layer_mapper->SetInputData(layer_faces);
    layer_mapper->SetScalarModeToUseCellData();
    layer_mapper->SetLookupTable(colors);
    layer_mapper->UseLookupTableScalarRangeOn();
    vtkNew<vtkActor> layer_actor;
    layer_actor->SetMapper(layer_mapper);
    layer_actor->GetProperty()->EdgeVisibilityOn();
    layer_actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
    layer_actor->GetProperty()->SetLineWidth(float(edge_width));
    layer_actor->GetProperty()->SetAmbient(0.3);
    layer_actor->GetProperty()->SetDiffuse(0.7);

    // The far side of the boundary as a faint ghost behind the layer, for context. Only its back
    // faces: the near ones would z-fight with the layer's outer faces, which lie on them.
    vtkNew<vtkPolyDataMapper> ghost_mapper;
    ghost_mapper->SetInputData(boundary);
    ghost_mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> ghost;
    ghost->SetMapper(ghost_mapper);
    ghost->GetProperty()->SetColor(0.6, 0.6, 0.65);
    ghost->GetProperty()->SetOpacity(0.2);
    ghost->GetProperty()->SetAmbient(1.0); // unlit: a flat silhouette, which also keeps the PNG small
    ghost->GetProperty()->SetDiffuse(0.0);
    ghost->GetProperty()->FrontfaceCullingOn();

    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(colors);
    bar->SetTitle("scaled Jacobian");
    bar->SetNumberOfLabels(6);
    bar->SetLabelFormat("%.1f");
    bar->DrawBelowRangeSwatchOn();
    bar->SetBelowRangeAnnotation("inverted");
    bar->SetOrientationToHorizontal();
    bar->SetPosition(0.12, 0.05);
    bar->SetWidth(0.76);
    bar->SetHeight(0.09);
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetColor(0.05, 0.05, 0.05);
    bar->GetTitleTextProperty()->SetFontSize(font);
    bar->GetTitleTextProperty()->ItalicOff();
    bar->GetTitleTextProperty()->ShadowOff();
    bar->GetLabelTextProperty()->SetColor(0.05, 0.05, 0.05);
    bar->GetLabelTextProperty()->SetFontSize(font * 4 / 5);
    bar->GetLabelTextProperty()->ItalicOff();
    bar->GetLabelTextProperty()->ShadowOff();
    bar->GetAnnotationTextProperty()->SetColor(0.05, 0.05, 0.05);
    bar->GetAnnotationTextProperty()->SetFontSize(font * 4 / 5);

    vtkNew<vtkRenderer> cut_view;
    cut_view->SetViewport(0.5, 0.0, 1.0, 1.0);
    cut_view->SetBackground(1, 1, 1);
    cut_view->UseDepthPeelingOn();
    cut_view->AddActor(layer_actor);
    cut_view->AddActor(ghost);
    cut_view->AddViewProp(bar);
    // A camera of its own, fitted to the layer and 35 degrees off the sweep direction there: a
    // layer deep in a long or curved sweep (a spring) is then large and face-on enough to read.
    Vector axis{0, 0, 0};
    vtkNew<vtkPoints> layer_points;
    for(std::size_t c : layer_cells)
      for(int j = 0; j < 4; ++j)
      {
        axis = axis + (points[hexahedra[c][j + 4]] - points[hexahedra[c][j]]);
        layer_points->InsertNextPoint(points[hexahedra[c][j]].data());
        layer_points->InsertNextPoint(points[hexahedra[c][j + 4]].data());
      }
    axis = normalized(axis);
    if(dot(axis, iso_direction) < 0) axis = -1.0 * axis; // the side the surface view looks from
    Vector side = normalized(iso_direction - dot(iso_direction, axis) * axis);
    if(dot(side, side) == 0) // swept along the view itself: any perpendicular will do
    {
      const Vector e = std::abs(axis[0]) < 0.5 ? Vector{1, 0, 0} : Vector{0, 1, 0};
      side = normalized(e - dot(e, axis) * axis);
    }
    const double angle = 35 * 3.14159265358979 / 180;
    const Vector from = std::cos(angle) * axis + std::sin(angle) * side;
    const Vector up = std::abs(normalized(from)[2]) > 0.99 ? Vector{0, 1, 0} : Vector{0, 0, 1};
    fit_camera(cut_view->GetActiveCamera(), layer_points, from, up, view_aspect, region);
    const bool layer_edges = edges_readable(layer_faces, cut_view->GetActiveCamera(), options.height);
    layer_actor->GetProperty()->SetEdgeVisibility(layer_edges);
    cut_view->AddViewProp(text_actor("middle layer " + std::to_string(middle + 1) + " of " + std::to_string(m) +
                                       ", " + std::to_string(layer_cells.size()) + " hexahedra" +
                                       (layer_edges ? "" : hidden_edges),
                                     font * 4 / 5, 0.03, 0.90, true));
    cut_view->ResetCameraClippingRange(); // after the ghost, which reaches beyond the layer
    window->AddRenderer(cut_view);
  }
  if(options.cut || !boundary_edges)
    surface_view->AddViewProp(text_actor(std::string("boundary surface") + (boundary_edges ? "" : hidden_edges),
                                         font * 4 / 5, 0.03, 0.90, true));

  vtkNew<vtkRenderer> overlay; // the title, across both views
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  if(!options.title.empty()) overlay->AddViewProp(text_actor(options.title, font, 0.015, 0.985, true));
  window->AddRenderer(overlay);

  surface_view->ResetCameraClippingRange();
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  int* dimensions = grab->GetOutput()->GetDimensions();
  if(dimensions[0] != options.width || dimensions[1] != options.height)
    throw Picture_error("the renderer gave a " + std::to_string(dimensions[0]) + "x" + std::to_string(dimensions[1]) +
                        " image instead of " + std::to_string(options.width) + "x" + std::to_string(options.height));

  Temporary_png temporary(png_filename);
  Error_catcher errors;
  vtkNew<vtkPNGWriter> writer;
  writer->SetCompressionLevel(9); // a few percent smaller, and the render dominates anyway
  writer->AddObserver(vtkCommand::ErrorEvent, errors.command);
  writer->SetFileName(temporary.path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if(writer->GetErrorCode() != 0 || !errors.message.empty())
    throw Picture_error("cannot write " + png_filename + (errors.message.empty() ? "" : ": " + errors.message));
  temporary.commit(png_filename);
}

} // namespace Sweep_mesher_3_picture
