// sweep_mesh: a closed triangulated solid in (OFF, OBJ, STL, PLY), an all-hexahedral mesh out;
// several touching solids (an imprinted assembly) in, one conformal mesh out.
//
// Exit status: 0 success; 1 bad input or unsweepable solid (no output written); 2 bad usage;
// 3 a mesh was produced but has inverted elements (it is written and the report says so).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_assembly_sweep_mesh_3.h>
#include <CGAL/make_sweep_mesh_3.h>
#include <CGAL/Sweep_mesher_3/Hexahedron_quality.h>
#include <CGAL/Sweep_mesher_3/IO/internal/Atomic_output_file.h>
#include <CGAL/Sweep_mesher_3/IO/write_hexahedral_mesh.h>
#include <CGAL/Sweep_mesher_3/IO/write_surface_faces.h>
#include <CGAL/Sweep_mesher_3/Solid_input.h>
#if SWEEP_MESHER_3_WITH_VTK
#include "Hex_mesh_picture.h" // VTK stays in its own library; this side passes plain arrays
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> // isatty
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
namespace SW = CGAL::Sweep_3;

namespace {

const char* const usage_text =
  "usage: sweep_mesh INPUT [INPUT ...] [-o OUTPUT.vtu|.msh|.mesh] [--size H] [--size-at x,y,z,h]... [--size-grading G]\n"
  "                  [--layers M] [--sharp-angle DEG] [--target-smoothing never|when-needed|always]\n"
  "                  [--optimize never|when-needed|always] [--band-pairing affine|closest|better]\n"
  "                  [--source-near x,y,z] [--target-near x,y,z]\n"
  "                  [--report REPORT.json] [--picture PICTURE.png [--picture-cut] [--picture-size WxH]]\n"
  "                  [--faces FACES.vtu] [--ascii] [--threads N] [--quiet]\n";

const char* const help_text =
  "Meshes a one-to-one sweepable solid with hexahedra (Roca, Sarrate and Huerta, IMR 2004).\n"
  "\n"
  "  INPUT                 closed triangulated surface: .off, .obj, .stl (ASCII or binary), .ply.\n"
  "                        Several inputs are the parts of an assembly, meshed into one conformal\n"
  "                        mesh (BlockId k for the k-th input): touching parts share their\n"
  "                        triangles there, or touch over planes (then they are imprinted), and\n"
  "                        each shared surface is a whole cap of one of its parts; -o is needed,\n"
  "                        --source-near, --target-near,\n"
  "                        --faces and --picture-cut are not taken (--picture colors by part)\n"
  "  -o OUTPUT             output mesh: .vtu (ParaView), .msh (Gmsh 4.1) or .mesh (MEDIT);\n"
  "                        default: INPUT with the extension .vtu\n"
  "  --size H              target element size (default: bounding-box diagonal / 30, or less\n"
  "                        where the chords of curved cap boundaries would lose more than 0.4 %\n"
  "                        of the volume)\n"
  "  --size-at x,y,z,h     element size h wanted near the point (x,y,z); repeatable. The size\n"
  "                        grows from h by G per unit of distance up to H (cap loops and source\n"
  "                        cap; the layers stay uniform)\n"
  "  --size-grading G      growth of the size away from each --size-at point (default 0.25)\n"
  "  --layers M            number of hexahedra layers along the sweep (default: from H and the\n"
  "                        length of the linking edges)\n"
  "  --sharp-angle DEG     dihedral angle above which an edge splits two faces (default 40)\n"
  "  --target-smoothing P  when the projected target cap is smoothed: never, when-needed (a\n"
  "                        projected quad folds or a node leaves the target; default) or always\n"
  "  --optimize P          when the hexahedra's inner nodes are optimized (the minimum scaled\n"
  "                        Jacobian never decreases): never, when-needed (an inverted hexahedron or\n"
  "                        a minimum below 0.5; default) or always\n"
  "  --band-pairing P      how the nodes of a band round a cap loop (a tube's wall) are paired\n"
  "                        from cap to cap: affine (the shift that fits an affine map of the caps\n"
  "                        best), closest (in space), or better (default: affine, and when its\n"
  "                        mesh is poor, closest too, keeping the better mesh)\n"
  "  --source-near x,y,z   choose as source cap the face nearest to this point (without it the\n"
  "                        larger cap is the source; when its mesh is poor, the caps are\n"
  "                        swapped too, keeping the better mesh)\n"
  "  --target-near x,y,z   choose as target cap the face nearest to this point\n"
  "  --report FILE.json    write the figures and the stage times as JSON\n"
  "  --ascii               write .vtu and .msh as text (default: binary, a third of the size)\n"
  "  --faces FILE.vtu      write the input triangles with the face found for each (FaceId, the\n"
  "                        'face k' of the messages) and its role (Role: 1 source cap, 2 target\n"
  "                        cap, 0 linking face; -1 for all when no sweep is found: then the faces\n"
  "                        at sharp edges are written, and no mesh)\n"
  "  --picture FILE.png    render the mesh's boundary with its element edges (needs a build with\n"
  "                        -DSWEEP_MESHER_3_WITH_VTK=ON and an X display: xvfb-run -a)\n"
  "  --picture-cut         add a view of the middle layer colored by scaled Jacobian\n"
  "  --picture-size WxH    the picture's size in pixels (default 1200x900)\n"
  "  --threads N           run the parallel stages on N threads (default: all cores; the mesh\n"
  "                        is the same for any N)\n"
  "  --quiet               print nothing but errors\n"
  "  --help                this text\n"
  "\n"
  "Exit status: 0 success; 1 bad input or unsweepable solid (no output written); 2 bad usage;\n"
  "3 mesh written but with inverted elements.\n";

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

double parse_number(const std::string& option, const std::string& text)
{
  std::size_t used = 0;
  double value = 0;
  try { value = std::stod(text, &used); }
  catch(const std::exception&) { used = 0; }
  if(used != text.size() || !std::isfinite(value))
    throw Usage_error(option + " expects a number, not '" + text + "'");
  return value;
}

// The policy named `text`, one of `choices` (listed in this order when it is none of them).
template <class Policy>
Policy parse_policy(const std::string& option, const std::string& text,
                    const std::vector<std::pair<std::string, Policy>>& choices)
{
  std::string names;
  for(std::size_t i = 0; i < choices.size(); ++i)
  {
    if(choices[i].first == text) return choices[i].second;
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  throw Usage_error(option + " expects " + names + ", not '" + text + "'");
}

Point_3 parse_point(const std::string& option, const std::string& text)
{
  std::vector<double> xyz;
  std::stringstream in(text);
  std::string item;
  while(std::getline(in, item, ',')) xyz.push_back(parse_number(option, item));
  if(xyz.size() != 3) throw Usage_error(option + " expects x,y,z, not '" + text + "'");
  return Point_3(xyz[0], xyz[1], xyz[2]);
}

// What the options choose for make_sweep_mesh_3(); 0 sizes and layers choose its defaults.
struct Sweep_choices
{
  double element_size = 0;
  std::vector<SW::Local_element_size<Point_3>> local_sizes;
  double size_grading = 0.25;
  std::size_t layers = 0;
  double sharp_edge_angle = SW::default_sharp_edge_angle;
  std::optional<Point_3> source_near, target_near;
  SW::Target_smoothing target_smoothing = SW::Target_smoothing::WHEN_NEEDED;
  SW::Mesh_optimization optimization = SW::Mesh_optimization::WHEN_NEEDED;
  SW::Band_correspondence band_correspondence = SW::Band_correspondence::BETTER_OF_BOTH;
};

struct Options
{
  std::string input, output, report, picture, faces;
  std::vector<std::string> more_inputs; // the other parts of an assembly
  SW::IO::File_encoding encoding = SW::IO::File_encoding::BINARY;
  bool quiet = false, picture_cut = false;
  std::size_t threads = 0; // 0: TBB's default, every core
  int picture_width = 1200, picture_height = 900;
  Sweep_choices sweep;
};

Options parse_arguments(int argc, char** argv)
{
  Options options;
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error(arg + " needs a value");
      return argv[++i];
    };
    if(arg == "--help" || arg == "-h") { std::cout << usage_text << "\n" << help_text; std::exit(EXIT_SUCCESS); }
    else if(arg == "-o") options.output = value();
    else if(arg == "--size")
    {
      options.sweep.element_size = parse_number(arg, value());
      if(!(options.sweep.element_size > 0)) throw Usage_error("--size must be positive");
    }
    else if(arg == "--size-at")
    {
      const std::string text = value();
      std::vector<double> xyzh;
      std::stringstream in(text);
      std::string item;
      while(std::getline(in, item, ',')) xyzh.push_back(parse_number(arg, item));
      if(xyzh.size() != 4) throw Usage_error("--size-at expects x,y,z,h, not '" + text + "'");
      if(!(xyzh[3] > 0)) throw Usage_error("--size-at: the size h must be positive, not '" + text + "'");
      options.sweep.local_sizes.push_back({Point_3(xyzh[0], xyzh[1], xyzh[2]), xyzh[3]});
    }
    else if(arg == "--size-grading")
    {
      options.sweep.size_grading = parse_number(arg, value());
      if(!(options.sweep.size_grading > 0)) throw Usage_error("--size-grading must be positive");
    }
    else if(arg == "--layers")
    {
      const double m = parse_number(arg, value());
      if(!(m >= 1) || m != std::floor(m)) throw Usage_error("--layers must be a positive integer");
      options.sweep.layers = std::size_t(m);
    }
    else if(arg == "--sharp-angle")
    {
      options.sweep.sharp_edge_angle = parse_number(arg, value());
      if(!(options.sweep.sharp_edge_angle > 0 && options.sweep.sharp_edge_angle < 180))
        throw Usage_error("--sharp-angle must be between 0 and 180 degrees");
    }
    else if(arg == "--target-smoothing")
      options.sweep.target_smoothing = parse_policy<SW::Target_smoothing>(
        arg, value(), {{"never", SW::Target_smoothing::NEVER}, {"when-needed", SW::Target_smoothing::WHEN_NEEDED},
                       {"always", SW::Target_smoothing::ALWAYS}});
    else if(arg == "--band-pairing")
      options.sweep.band_correspondence = parse_policy<SW::Band_correspondence>(
        arg, value(), {{"affine", SW::Band_correspondence::AFFINE_CAPS}, {"closest", SW::Band_correspondence::CLOSEST_IN_SPACE},
                       {"better", SW::Band_correspondence::BETTER_OF_BOTH}});
    else if(arg == "--optimize")
      options.sweep.optimization = parse_policy<SW::Mesh_optimization>(
        arg, value(), {{"never", SW::Mesh_optimization::NEVER}, {"when-needed", SW::Mesh_optimization::WHEN_NEEDED},
                       {"always", SW::Mesh_optimization::ALWAYS}});
    else if(arg == "--source-near") options.sweep.source_near = parse_point(arg, value());
    else if(arg == "--target-near") options.sweep.target_near = parse_point(arg, value());
    else if(arg == "--report") options.report = value();
    else if(arg == "--faces") options.faces = value();
    else if(arg == "--picture") options.picture = value();
    else if(arg == "--picture-cut") options.picture_cut = true;
    else if(arg == "--picture-size")
    {
      const std::string text = value();
      const std::size_t x = text.find('x');
      const double w = parse_number(arg, text.substr(0, x));
      const double h = x == std::string::npos ? 0 : parse_number(arg, text.substr(x + 1));
      if(!(w >= 16 && h >= 16 && w <= 16384 && h <= 16384) || w != std::floor(w) || h != std::floor(h))
        throw Usage_error("--picture-size expects WxH, two integers from 16 to 16384, not '" + text + "'");
      options.picture_width = int(w);
      options.picture_height = int(h);
    }
    else if(arg == "--threads")
    {
      const std::string text = value();
      const double n = parse_number(arg, text);
      if(!(n >= 1 && n <= 1024) || n != std::floor(n))
        throw Usage_error("--threads expects an integer from 1 to 1024, not '" + text + "'");
      options.threads = std::size_t(n);
    }
    else if(arg == "--quiet") options.quiet = true;
    else if(arg == "--ascii") options.encoding = SW::IO::File_encoding::ASCII;
    else if(!arg.empty() && arg[0] == '-') throw Usage_error("unknown option " + arg);
    else if(options.input.empty()) options.input = arg;
    else options.more_inputs.push_back(arg);
  }
  if(options.input.empty()) throw Usage_error("no input file");
  if(!options.more_inputs.empty())
  {
    if(options.output.empty()) throw Usage_error("an assembly (several inputs) needs -o OUTPUT");
    if(options.sweep.source_near || options.sweep.target_near)
      throw Usage_error("--source-near and --target-near are not taken for an assembly: its shared surfaces decide the caps");
    if(!options.faces.empty() || options.picture_cut)
      throw Usage_error("--faces and --picture-cut are not supported for an assembly yet");
  }
  if(options.picture.empty() && (options.picture_cut || options.picture_width != 1200 || options.picture_height != 900))
    throw Usage_error("--picture-cut and --picture-size need --picture FILE.png");
#if !SWEEP_MESHER_3_WITH_VTK
  if(!options.picture.empty())
    throw Usage_error("--picture needs a build with -DSWEEP_MESHER_3_WITH_VTK=ON (Debian package libvtk9-dev)");
#endif
  if(options.output.empty())
  {
    const std::size_t dot = options.input.find_last_of('.'), slash = options.input.find_last_of('/');
    const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    options.output = (has_extension ? options.input.substr(0, dot) : options.input) + ".vtu";
  }
  return options;
}

std::string json_string(const std::string& s)
{
  std::ostringstream out;
  out << '"';
  for(char c : s)
  {
    if(c == '"' || c == '\\') out << '\\' << c;
    else if(c == '\n') out << "\\n";
    else if(static_cast<unsigned char>(c) < 0x20) out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
    else out << c;
  }
  out << '"';
  return out.str();
}

// The threads the parallel stages may use (1 without TBB).
std::size_t worker_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
#else
  return 1;
#endif
}

// The figures every report ends with; the file is then written atomically.
void finish_report(const std::string& filename, std::ostringstream& json, const SW::Quality_summary& quality,
                   std::size_t vertices, const std::vector<std::pair<std::string, double>>& stage_seconds)
{
  json << "  \"hexahedra\": " << quality.number_of_hexahedra << ",\n"
       << "  \"vertices\": " << vertices << ",\n"
       << "  \"min_scaled_jacobian\": " << quality.min_scaled_jacobian << ",\n"
       << "  \"mean_scaled_jacobian\": " << quality.mean_scaled_jacobian << ",\n"
       << "  \"inverted\": " << quality.number_of_inverted << ",\n"
       << "  \"threads\": " << worker_threads() << ",\n"
       << "  \"stage_seconds\": {";
  // A stage that ran more than once (retry, optimize) is one key with its total: JSON readers
  // keep one value per key.
  std::vector<std::pair<std::string, double>> totals;
  for(const auto& stage : stage_seconds)
  {
    const auto same = std::find_if(totals.begin(), totals.end(), [&](const auto& t) { return t.first == stage.first; });
    if(same == totals.end()) totals.push_back(stage);
    else same->second += stage.second;
  }
  for(std::size_t i = 0; i < totals.size(); ++i)
    json << (i ? ", " : "") << json_string(totals[i].first) << ": " << totals[i].second;
  json << "}\n}\n";
  SW::IO::internal::Atomic_output_file file(filename);
  file.stream() << json.str();
  file.commit();
}

// 0, or 3 for a mesh written with inverted hexahedra (said on the error stream).
int exit_status(const Options& options, const SW::Quality_summary& quality)
{
  if(quality.number_of_inverted == 0) return EXIT_SUCCESS;
  std::cerr << "sweep_mesh: the mesh written to " << options.output << " has " << quality.number_of_inverted
            << " inverted hexahedra" << std::endl;
  return 3;
}

// The summary line of a mesh.
void print_summary(const SW::Quality_summary& quality, std::size_t vertices)
{
  std::cout << "hexahedra " << quality.number_of_hexahedra << ", vertices " << vertices << std::setprecision(4)
            << ", scaled Jacobian min " << quality.min_scaled_jacobian << " mean " << quality.mean_scaled_jacobian
            << ", inverted " << quality.number_of_inverted << std::endl;
}

void write_report(const std::string& filename, const Options& options, const SW::Solid_sweep_report& sweep,
                  const SW::Quality_summary& quality, std::size_t vertices,
                  const std::vector<std::pair<std::string, double>>& stage_seconds)
{
  std::ostringstream json;
  json << std::setprecision(17) << "{\n"
       << "  \"input\": " << json_string(options.input) << ",\n"
       << "  \"output\": " << json_string(options.output) << ",\n"
       << "  \"sweep\": " << json_string(sweep.description) << ",\n"
       << "  \"reoriented_input\": " << (sweep.input_reoriented ? "true" : "false") << ",\n"
       << "  \"element_size\": " << sweep.element_size << ",\n"
       << "  \"size_from_curvature\": " << (sweep.size_from_curvature ? "true" : "false") << ",\n"
       << "  \"layers\": " << sweep.layers << ",\n"
       << "  \"source_cap_quadrilaterals\": " << sweep.source_quads << ",\n"
       << "  \"source_cap_min_scaled_jacobian\": " << sweep.source_cap_min_scaled_jacobian << ",\n"
       << "  \"source_cap_mean_scaled_jacobian\": " << sweep.source_cap_mean_scaled_jacobian << ",\n"
       << "  \"band_correspondence\": " << json_string(sweep.band_correspondence) << ",\n"
       << "  \"caps_swapped\": " << (sweep.caps_swapped ? "true" : "false") << ",\n"
       << "  \"levels_by_height\": " << (sweep.levels_by_height ? "true" : "false") << ",\n"
       << "  \"recognition_pass\": " << sweep.recognition_pass << ",\n"
       << "  \"target_smoothed\": " << (sweep.target_smoothing.smoothed ? "true" : "false") << ",\n"
       << "  \"target_folded_before\": " << sweep.target_smoothing.folded_before << ",\n"
       << "  \"target_outside_before\": " << sweep.target_smoothing.outside_before << ",\n"
       << "  \"optimized\": " << (sweep.optimization.optimized ? "true" : "false") << ",\n"
       << "  \"min_scaled_jacobian_before_optimization\": " << sweep.optimization.min_before << ",\n"
       << "  \"inverted_before_optimization\": " << sweep.optimization.inverted_before << ",\n"
       << "  \"optimization_node_moves\": " << sweep.optimization.moved_nodes << ",\n"
       << "  \"optimization_seconds\": " << sweep.optimization.seconds << ",\n";
  finish_report(filename, json, quality, vertices, stage_seconds);
}

// The figures of the hexahedra of each block (an assembly's part) and of all.
struct Block_quality
{
  std::size_t hexahedra = 0, inverted = 0;
  double min_scaled_jacobian = 1, mean_scaled_jacobian = 0;
};

std::vector<Block_quality> quality_by_block(const SW::Hexahedral_mesh_3<Point_3>& mesh, const std::vector<double>& scaled_jacobians)
{
  std::vector<Block_quality> blocks(mesh.number_of_blocks());
  for(std::size_t h = 0; h < scaled_jacobians.size(); ++h)
  {
    Block_quality& b = blocks[mesh.block_id(h) - 1];
    ++b.hexahedra;
    b.min_scaled_jacobian = std::min(b.min_scaled_jacobian, scaled_jacobians[h]);
    b.mean_scaled_jacobian += scaled_jacobians[h];
    if(!(scaled_jacobians[h] > 0)) ++b.inverted;
  }
  for(Block_quality& b : blocks)
    if(b.hexahedra > 0) b.mean_scaled_jacobian /= double(b.hexahedra);
  return blocks;
}

void write_assembly_report(const std::string& filename, const Options& options, const SW::Assembly_sweep_report& assembly,
                           const SW::Quality_summary& quality, const std::vector<Block_quality>& blocks, std::size_t vertices,
                           const std::vector<std::pair<std::string, double>>& stage_seconds)
{
  std::vector<std::string> inputs{options.input};
  inputs.insert(inputs.end(), options.more_inputs.begin(), options.more_inputs.end());
  std::ostringstream json;
  json << std::setprecision(17) << "{\n  \"inputs\": [";
  for(std::size_t p = 0; p < inputs.size(); ++p) json << (p ? ", " : "") << json_string(inputs[p]);
  json << "],\n  \"output\": " << json_string(options.output) << ",\n  \"meshing_order\": [";
  for(std::size_t i = 0; i < assembly.meshing_order.size(); ++i) json << (i ? ", " : "") << assembly.meshing_order[i] + 1;
  json << "],\n  \"parts\": [\n";
  for(std::size_t p = 0; p < assembly.parts.size(); ++p)
  {
    const SW::Solid_sweep_report& sweep = assembly.parts[p];
    const Block_quality& b = blocks[p];
    json << "    {\"block_id\": " << p + 1 << ", \"input\": " << json_string(inputs[p])
         << ", \"sweep\": " << json_string(sweep.description) << ", \"element_size\": " << sweep.element_size
         << ", \"layers\": " << sweep.layers << ", \"source_cap_quadrilaterals\": " << sweep.source_quads
         << ", \"hexahedra\": " << b.hexahedra << ", \"min_scaled_jacobian\": " << b.min_scaled_jacobian
         << ", \"mean_scaled_jacobian\": " << b.mean_scaled_jacobian << ", \"inverted\": " << b.inverted << "}"
         << (p + 1 < assembly.parts.size() ? "," : "") << "\n";
  }
  json << "  ],\n  \"interfaces\": [\n";
  for(std::size_t k = 0; k < assembly.interfaces.size(); ++k)
  {
    const SW::Assembly_interface_report& i = assembly.interfaces[k];
    json << "    {\"parts\": [" << i.first_part + 1 << ", " << i.second_part + 1 << "], \"role\": " << json_string(i.role)
         << ", \"triangles\": " << i.triangles << ", \"quadrilaterals\": " << i.quadrilaterals
         << ", \"imprinted\": " << (i.imprinted ? "true" : "false") << "}"
         << (k + 1 < assembly.interfaces.size() ? "," : "") << "\n";
  }
  json << "  ],\n  \"nodes_made_twice\": " << assembly.nodes_made_twice << ",\n";
  finish_report(filename, json, quality, vertices, stage_seconds);
}

// The library names parts by their position ("part 2"); the first mention of each also gets the
// file it was read from: "part 2 (b.off)".
std::string with_file_names(std::string message, const std::vector<std::string>& inputs)
{
  for(std::size_t k = inputs.size(); k >= 1; --k)
  {
    const std::string name = "part " + std::to_string(k);
    for(std::size_t at = message.find(name); at != std::string::npos; at = message.find(name, at + 1))
    {
      const std::size_t end = at + name.size();
      if(end < message.size() && std::isdigit(static_cast<unsigned char>(message[end]))) continue; // "part 12"
      message.insert(end, " (" + inputs[k - 1] + ")");
      break;
    }
  }
  return message;
}

#if SWEEP_MESHER_3_WITH_VTK
// The mesh's points as the renderer takes them.
std::vector<std::array<double, 3>> picture_points(const SW::Hexahedral_mesh_3<Point_3>& mesh)
{
  std::vector<std::array<double, 3>> points;
  points.reserve(mesh.number_of_vertices());
  for(const Point_3& p : mesh.points()) points.push_back({p.x(), p.y(), p.z()});
  return points;
}

// The renderer's own cell type (it knows nothing of the mesher's index type).
std::vector<std::array<std::size_t, 8>> picture_hexahedra(const SW::Hexahedral_mesh_3<Point_3>& mesh)
{
  std::vector<std::array<std::size_t, 8>> hexahedra(mesh.number_of_hexahedra());
  for(std::size_t c = 0; c < hexahedra.size(); ++c)
    std::copy(mesh.hexahedra()[c].begin(), mesh.hexahedra()[c].end(), hexahedra[c].begin());
  return hexahedra;
}

// The picture's size and view, as the options ask.
Sweep_mesher_3_picture::Hex_mesh_picture_options picture_options(const Options& options)
{
  Sweep_mesher_3_picture::Hex_mesh_picture_options picture;
  picture.cut = options.picture_cut;
  picture.width = options.picture_width;
  picture.height = options.picture_height;
  return picture;
}

// The assembly's boundary colored by part.
void write_assembly_picture(const Options& options, const SW::Hexahedral_mesh_3<Point_3>& mesh, const SW::Quality_summary& quality)
{
  namespace P = Sweep_mesher_3_picture;
  P::Hex_mesh_picture_options picture = picture_options(options);
  picture.cell_blocks = mesh.block_ids();
  std::ostringstream title;
  title << mesh.number_of_blocks() << " parts: " << quality.number_of_hexahedra << " hexahedra, scaled Jacobian min "
        << std::fixed << std::setprecision(2) << quality.min_scaled_jacobian << " mean " << quality.mean_scaled_jacobian;
  picture.title = title.str();
  P::write_hex_mesh_picture(options.picture, picture_points(mesh), picture_hexahedra(mesh), {}, {}, picture);
}
#endif

// A one-line progress bar of the stage at work, on the terminal (stderr): the library's long
// stages say how far they are (the visitor's progress()), the program's own say that they run.
// Nothing when stderr is not a terminal (piped, redirected) or with --quiet.
class Progress_line
{
public:
  explicit Progress_line(bool enabled) : enabled_(enabled) {}
  void show(const std::string& stage, double fraction)
  {
    if(!enabled_) return;
    const int percent = int(std::lround(100 * std::clamp(fraction, 0., 1.)));
    if(shown_ && stage == stage_ && percent == percent_) return;
    const int width = 30, filled = percent * width / 100;
    std::cerr << "\r\033[K" << stage << " [" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
              << percent << " %" << std::flush;
    stage_ = stage;
    percent_ = percent;
    shown_ = true;
  }
  void working(const std::string& stage)
  {
    if(!enabled_) return;
    std::cerr << "\r\033[K" << stage << " ..." << std::flush;
    shown_ = true;
    percent_ = -1;
  }
  void clear()
  {
    if(!shown_) return;
    std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }

private:
  bool enabled_;
  bool shown_ = false;
  std::string stage_;
  int percent_ = -1;
};

bool stderr_is_a_terminal()
{
#if defined(__unix__) || defined(__APPLE__)
  return isatty(fileno(stderr)) != 0;
#else
  return false;
#endif
}

// The stage lines and times as the work goes, and the progress bar (the visitor is copied: it
// holds references).
template <class StageDone>
struct Stage_printer : SW::Default_sweep_visitor
{
  const StageDone& print;
  Progress_line& bar;
  Stage_printer(const StageDone& p, Progress_line& b) : print(p), bar(b) {}
  void after_stage(const std::string& stage, const std::string& summary) const { print(stage, summary); }
  void progress(const std::string& stage, double fraction) const { bar.show(stage, fraction); }
};

// Several inputs: the parts of an assembly, one conformal mesh.
template <class StageDone>
int mesh_assembly(const Options& options, const StageDone& stage_done, Progress_line& bar,
                  std::vector<std::pair<std::string, double>>& stage_seconds)
{
  std::vector<std::string> inputs{options.input};
  inputs.insert(inputs.end(), options.more_inputs.begin(), options.more_inputs.end());
  try
  {
    std::vector<CGAL::Surface_mesh<Point_3>> parts(inputs.size());
    for(std::size_t p = 0; p < inputs.size(); ++p)
    {
      const SW::Solid_input_report input = SW::read_solid(inputs[p], parts[p]);
      stage_done("read part " + std::to_string(p + 1), input.summary());
    }
    const Sweep_choices& c = options.sweep;
    SW::Assembly_sweep_report assembly;
    const SW::Hexahedral_mesh_3<Point_3> mesh =
      CGAL::make_assembly_sweep_mesh_3(parts, CGAL::parameters::element_size(c.element_size)
                                                .local_element_sizes(c.local_sizes)
                                                .size_grading(c.size_grading)
                                                .number_of_layers(c.layers)
                                                .sharp_edge_angle(c.sharp_edge_angle)
                                                .target_smoothing(c.target_smoothing)
                                                .mesh_optimization(c.optimization)
                                                .band_correspondence(c.band_correspondence)
                                                .validate_input(false)
                                                .sweep_report(assembly)
                                                .visitor(Stage_printer<StageDone>(stage_done, bar)));
    bar.working("quality");
    std::vector<double> scaled_jacobians;
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh, scaled_jacobians);
    const std::vector<Block_quality> blocks = quality_by_block(mesh, scaled_jacobians);
    stage_done("quality", "");
    bar.working("write");
    SW::IO::write_hexahedral_mesh(options.output, mesh, {{"scaled_jacobian", scaled_jacobians}}, options.encoding);
    stage_done("write", options.output);
    std::string picture_failure; // the mesh and the report stay even if the picture fails
#if SWEEP_MESHER_3_WITH_VTK
    if(!options.picture.empty())
    {
      try
      {
        write_assembly_picture(options, mesh, quality);
        stage_done("picture", options.picture);
      }
      catch(const Sweep_mesher_3_picture::Picture_error& e) { picture_failure = e.what(); }
    }
#endif
    if(!options.report.empty())
      write_assembly_report(options.report, options, assembly, quality, blocks, mesh.number_of_vertices(), stage_seconds);
    if(!options.quiet)
    {
      print_summary(quality, mesh.number_of_vertices());
      for(std::size_t p = 0; p < blocks.size(); ++p)
        std::cout << "  part " << p + 1 << " (BlockId " << p + 1 << "): hexahedra " << blocks[p].hexahedra
                  << ", scaled Jacobian min " << blocks[p].min_scaled_jacobian << " mean "
                  << blocks[p].mean_scaled_jacobian << ", inverted " << blocks[p].inverted << std::endl;
    }
    if(!picture_failure.empty())
    {
      std::cerr << "sweep_mesh: " << options.picture << ": " << picture_failure << std::endl;
      return EXIT_FAILURE;
    }
    return exit_status(options, quality);
  }
  catch(const SW::Sweep_error& e)
  {
    bar.clear();
    std::cerr << "sweep_mesh: " << with_file_names(e.what(), inputs) << std::endl;
    return EXIT_FAILURE;
  }
  catch(const std::bad_alloc&)
  {
    bar.clear();
    std::cerr << "sweep_mesh: out of memory (the mesh asked for is too large for this machine: try a larger --size)" << std::endl;
    return EXIT_FAILURE;
  }
  catch(const std::exception& e)
  {
    bar.clear();
    std::string what = e.what();
    for(char& ch : what) if(ch == '\n' || ch == '\r') ch = ' ';
    std::cerr << "sweep_mesh: " << what << std::endl;
    return EXIT_FAILURE;
  }
}

#if SWEEP_MESHER_3_WITH_VTK
void write_picture(const Options& options, const SW::Hexahedral_mesh_3<Point_3>& mesh, std::size_t layers,
                   const std::vector<double>& scaled_jacobians, const SW::Quality_summary& quality)
{
  namespace P = Sweep_mesher_3_picture;
  const std::vector<std::array<double, 3>> points = picture_points(mesh);
  P::Hex_mesh_picture_options picture = picture_options(options);
  const std::size_t slash = options.input.find_last_of('/');
  std::ostringstream title;
  title << options.input.substr(slash == std::string::npos ? 0 : slash + 1) << ": " << quality.number_of_hexahedra
        << " hexahedra, scaled Jacobian min " << std::fixed << std::setprecision(2) << quality.min_scaled_jacobian
        << " mean " << quality.mean_scaled_jacobian;
  picture.title = title.str();
  // Node i of layer k is k * N + i (Hexahedra_from_layers.h).
  const std::size_t nodes_per_layer = mesh.number_of_vertices() / (layers + 1);
  const std::vector<std::array<std::size_t, 8>> hexahedra = picture_hexahedra(mesh);
  P::write_hex_mesh_picture(options.picture, points, hexahedra, scaled_jacobians,
                            P::layers_of_swept_cells(hexahedra, nodes_per_layer), picture);
}
#endif

} // namespace

int main(int argc, char** argv)
{
  Options options;
  try { options = parse_arguments(argc, argv); }
  catch(const Usage_error& e)
  {
    std::cerr << "sweep_mesh: " << e.what() << "\n" << usage_text;
    return 2;
  }

#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> thread_limit;
  if(options.threads > 0) thread_limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
#endif
  std::vector<std::pair<std::string, double>> stage_seconds;
  auto clock = std::chrono::steady_clock::now();
  Progress_line bar(!options.quiet && stderr_is_a_terminal());
  const auto stage_done = [&](const std::string& stage, const std::string& what) {
    bar.clear();
    const auto now = std::chrono::steady_clock::now();
    stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - clock).count());
    clock = now;
    if(!options.quiet)
      std::cout << std::left << std::setw(22) << (stage.size() < 22 ? stage : stage + " ") << std::right << std::fixed << std::setprecision(3)
                << stage_seconds.back().second << " s  " << what << std::endl;
  };

#if SWEEP_MESHER_3_WITH_VTK
  // Before any work: without a display nothing could be drawn, so nothing is written.
  try { if(!options.picture.empty()) Sweep_mesher_3_picture::check_picture_display(); }
  catch(const Sweep_mesher_3_picture::Picture_error& e)
  {
    std::cerr << "sweep_mesh: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
#endif
  if(!options.more_inputs.empty()) return mesh_assembly(options, stage_done, bar, stage_seconds);

  try
  {
    CGAL::Surface_mesh<Point_3> solid;
    bar.working("read and validate");
    const SW::Solid_input_report input = SW::read_solid(options.input, solid);
    stage_done("read and validate", input.summary());

    SW::Solid_sweep_report sweep;
    const Sweep_choices& c = options.sweep;
    const SW::Hexahedral_mesh_3<Point_3> mesh = [&] {
      try
      {
        // read_solid() has validated the solid.
        return CGAL::make_sweep_mesh_3(solid, CGAL::parameters::element_size(c.element_size)
                                                .local_element_sizes(c.local_sizes)
                                                .size_grading(c.size_grading)
                                                .number_of_layers(c.layers)
                                                .sharp_edge_angle(c.sharp_edge_angle)
                                                .source_near(c.source_near)
                                                .target_near(c.target_near)
                                                .target_smoothing(c.target_smoothing)
                                                .mesh_optimization(c.optimization)
                                                .band_correspondence(c.band_correspondence)
                                                .validate_input(false)
                                                .sweep_report(sweep)
                                                .visitor(Stage_printer<decltype(stage_done)>(stage_done, bar)));
      }
      catch(const SW::Sweep_error& e)
      {
        bar.clear();
        // The report has the faces at sharp edges when no sweep was found.
        if(!options.faces.empty() && e.code() == SW::Error_code::NOT_SWEEPABLE)
          SW::IO::write_surface_faces_VTU(options.faces, solid, sweep.face_of_triangle);
        throw;
      }
    }();
    sweep.input = input;
    sweep.input_reoriented = input.reoriented;
    if(!options.faces.empty())
    {
      SW::IO::write_surface_faces_VTU(options.faces, solid, sweep.face_of_triangle,
                                      std::make_pair(sweep.source_face, sweep.target_face));
      stage_done("write faces", options.faces);
    }

    bar.working("quality");
    std::vector<double> scaled_jacobians;
    const SW::Quality_summary quality = SW::compute_quality_summary(mesh, scaled_jacobians);
    stage_done("quality", "");
    bar.working("write");
    SW::IO::write_hexahedral_mesh(options.output, mesh, {{"scaled_jacobian", scaled_jacobians}}, options.encoding);
    stage_done("write", options.output);
    std::string picture_failure; // the mesh and the report stay even if the picture fails
#if SWEEP_MESHER_3_WITH_VTK
    if(!options.picture.empty())
    {
      try
      {
        write_picture(options, mesh, sweep.layers, scaled_jacobians, quality);
        stage_done("picture", options.picture);
      }
      catch(const Sweep_mesher_3_picture::Picture_error& e) { picture_failure = e.what(); }
    }
#endif
    if(!options.report.empty()) write_report(options.report, options, sweep, quality, mesh.number_of_vertices(), stage_seconds);
    if(!options.quiet)
    {
      print_summary(quality, mesh.number_of_vertices());
    }
    if(!picture_failure.empty())
    {
      std::cerr << "sweep_mesh: " << options.picture << ": " << picture_failure << std::endl;
      return EXIT_FAILURE;
    }
    return exit_status(options, quality);
  }
  catch(const SW::Sweep_error& e)
  {
    bar.clear();
    // read_solid() names the file; the later stages do not, and a refusal always does.
    const std::string what = e.what();
    std::cerr << "sweep_mesh: " << (what.compare(0, options.input.size() + 1, options.input + ":") == 0 ? "" : options.input + ": ")
              << what << std::endl;
    return EXIT_FAILURE;
  }
  catch(const std::bad_alloc&) // read_solid() checks the file's counts: only a mesh too large for the memory gets here
  {
    bar.clear();
    std::cerr << "sweep_mesh: " << options.input << ": out of memory (the mesh asked for is too large for this "
                 "machine: try a larger --size)" << std::endl;
    return EXIT_FAILURE;
  }
  catch(const std::exception& e) // a stage's own precondition: still a clean refusal, no output
  {
    bar.clear();
    std::string what = e.what(); // CGAL's precondition texts span lines: a refusal is one line
    for(char& c : what) if(c == '\n' || c == '\r') c = ' ';
    std::cerr << "sweep_mesh: " << options.input << ": " << what << std::endl;
    return EXIT_FAILURE;
  }
}
