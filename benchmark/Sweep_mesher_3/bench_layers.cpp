// Benchmark of step 4 of the sweep (section 2.4 of Roca, Sarrate & Huerta, IMR 2004):
// `compute_layers` (eq. 27-28: two 9x9 least-squares fits per inner level, then one blended
// affine map per node) and `assemble_hexahedra`, from 10^3 to 10^7 hexahedra.
//
// Input (built once per size, outside the timed region): an O-grid of a curved disc cap
// (make_disc_o_grid, converted by make_cap_quad_mesh), levels obtained by a twisted and scaled
// sweep of its boundary loop nodes, x_k = R_z(t a) S(t) x + t h with t = k/m, and target nodes
// that are the t = 1 image of the source nodes (the target cap stored in source order).
//
// Every timed iteration writes into fresh output arrays, as Sweep_mesher_3::mesh() does, so the
// figures include allocation and first touch of the output pages; releasing them is not timed.
//
//   bench_layers [google benchmark flags]      the timings
//   bench_layers --peak_memory=H               one run of both stages at size H (10^3..10^7),
//                                              prints peak RSS and the output arrays' size
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Cap_quad_mesh.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Hexahedra_from_layers.h>
#include <CGAL/Sweep_mesher_3/Hexahedral_mesh_3.h>
#include <CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h>
#include <CGAL/Sweep_mesher_3/Parametric_surfaces_3.h>
#include <CGAL/Sweep_mesher_3/Structured_cap_meshes.h>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Sweep_3::Hexahedral_mesh_3<Point_3> Hex_mesh;
namespace SW = CGAL::Sweep_3;

// Cap O-grid (n x n block, `rings` rings: N = (n+1)^2 + 4n rings nodes, F = n^2 + 4n rings
// quads, 4n loop nodes) and m intervals, chosen so that m F is close to the nominal size.
struct Size
{
  std::size_t n, rings, m;
};
const std::map<long, Size>& sizes()
{
  static const std::map<long, Size> table = {
    {1000, {6, 3, 10}},         // F = 108,    m = 10  ->     1 080 hexahedra
    {10000, {12, 6, 25}},       // F = 432,    m = 25  ->    10 800
    {100000, {25, 12, 55}},     // F = 1 825,  m = 55  ->   100 375
    {1000000, {50, 25, 133}},   // F = 7 500,  m = 133 ->   997 500
    {10000000, {110, 55, 275}}, // F = 36 300, m = 275 -> 9 982 500
  };
  return table;
}

struct Input
{
  SW::Cap_quad_mesh cap;
  SW::Sweep_levels levels;
  std::vector<std::size_t> loop_node_to_cap_node;
  std::vector<Eigen::Vector3d> target_nodes;
  std::vector<std::vector<std::size_t>> side_patch_of_edge;

  std::size_t N() const { return cap.number_of_nodes(); }
  std::size_t F() const { return cap.quads.size(); }
  std::size_t m() const { return levels.intervals; }
  std::size_t loop_nodes() const { return levels.loop_nodes; }
  std::size_t hexahedra() const { return m() * F(); }
  // Nodes placed by the blended map of eq. (27)-(28): inner levels, loop nodes excluded.
  std::size_t inner_nodes() const { return (m() - 1) * (N() - loop_nodes()); }
  std::size_t layer_points() const { return (m() + 1) * N(); }
  std::size_t boundary_quads() const { return 2 * F() + m() * loop_nodes(); }
  // The output arrays of Hexahedral_mesh_3 at their exact sizes.
  std::size_t output_bytes() const
  {
    return layer_points() * sizeof(Point_3) + hexahedra() * sizeof(Hex_mesh::Hexahedron) +
           boundary_quads() * sizeof(Hex_mesh::Boundary_quad);
  }
};

// Level t of the sweep: twist by 60 degrees, scale the cross section by 1.5, rise by 3.
Eigen::Vector3d sweep_map(const Eigen::Vector3d& x, double t)
{
  const double s = 1 + 0.5 * t;
  const Eigen::Vector3d scaled(s * x[0], s * x[1], x[2]);
  return Eigen::AngleAxisd(t * std::acos(-1.) / 3, Eigen::Vector3d::UnitZ()) * scaled + Eigen::Vector3d(0, 0, 3 * t);
}

std::unique_ptr<Input> make_input(const Size& size)
{
  // A curved source cap: the paraboloid z = 0.2 (u^2 + v^2) over the unit disc.
  const auto phi = [](const Point_2& p) { return Point_3(p.x(), p.y(), 0.2 * (p.x() * p.x() + p.y() * p.y())); };
  const auto surface = SW::make_function_surface<K>(std::function<Point_3(const Point_2&)>(phi));
  Surface_mesh mesh;
  SW::make_disc_o_grid(mesh, surface, size.n, size.rings, K());
  const auto uv = mesh.property_map<Surface_mesh::Vertex_index, Point_2>("v:uv").first;

  std::unique_ptr<Input> in(new Input);
  in->cap = SW::make_cap_quad_mesh(mesh, mesh.points(), uv, K());
  for(const auto& loop : in->cap.boundary_loops)
  {
    in->loop_node_to_cap_node.insert(in->loop_node_to_cap_node.end(), loop.begin(), loop.end());
    std::vector<std::size_t> sides;
    for(std::size_t j = 0; j < loop.size(); ++j) sides.push_back(4 * j / loop.size()); // four linking sides
    in->side_patch_of_edge.push_back(sides);
  }
  const std::size_t n = in->loop_node_to_cap_node.size(), m = size.m;
  in->levels.loop_nodes = n;
  in->levels.intervals = m;
  in->levels.nodes.resize((m + 1) * n);
  for(std::size_t k = 0; k <= m; ++k)
    for(std::size_t j = 0; j < n; ++j)
      in->levels.node(k, j) = sweep_map(in->cap.points[in->loop_node_to_cap_node[j]], double(k) / double(m));
  for(const Eigen::Vector3d& p : in->cap.points) in->target_nodes.push_back(sweep_map(p, 1.));
  return in;
}

const Input& input(long hexahedra)
{
  static std::map<long, std::unique_ptr<Input>> cache;
  auto& slot = cache[hexahedra];
  if(!slot) slot = make_input(sizes().at(hexahedra));
  return *slot;
}

void set_counters(benchmark::State& state, const Input& in)
{
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(in.inner_nodes()));
  state.counters["hexahedra"] = double(in.hexahedra());
  state.counters["inner_nodes"] = double(in.inner_nodes());
  state.counters["m"] = double(in.m());
  state.counters["cap_nodes"] = double(in.N());
  state.counters["hexahedra_per_second"] = benchmark::Counter(double(in.hexahedra()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["layer_points_per_second"] = benchmark::Counter(double(in.layer_points()), benchmark::Counter::kIsIterationInvariantRate);
}

// Memory-bandwidth reference: the (m + 1) N layer points written as copies of the source nodes
// into a fresh array, with the same Eigen -> Point_3 conversion and the same first touch.
void BM_copy_baseline(benchmark::State& state)
{
  const Input& in = input(state.range(0));
  for(auto _ : state)
  {
    std::vector<Point_3> points;
    points.reserve(in.layer_points());
    for(std::size_t k = 0; k <= in.m(); ++k)
      for(const Eigen::Vector3d& p : in.cap.points) points.push_back(SW::internal::to_point_3(p, K()));
    benchmark::DoNotOptimize(points.data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    std::vector<Point_3>().swap(points);
    state.ResumeTiming();
  }
  set_counters(state, in);
}

// Memory-bandwidth reference for both stages: the layer points as above, and m F hexahedra of
// trivial content (eight consecutive indices) with the cap and side quads, into fresh arrays.
void BM_output_write_baseline(benchmark::State& state)
{
  const Input& in = input(state.range(0));
  for(auto _ : state)
  {
    std::unique_ptr<Hex_mesh> mesh(new Hex_mesh);
    mesh->points().reserve(in.layer_points());
    for(std::size_t k = 0; k <= in.m(); ++k)
      for(const Eigen::Vector3d& p : in.cap.points) mesh->points().push_back(SW::internal::to_point_3(p, K()));
    mesh->hexahedra().reserve(in.hexahedra());
    for(std::size_t h = 0; h < in.hexahedra(); ++h)
      mesh->hexahedra().push_back({h, h + 1, h + 2, h + 3, h + 4, h + 5, h + 6, h + 7});
    mesh->boundary_quads().reserve(in.boundary_quads());
    for(std::size_t f = 0; f < in.boundary_quads(); ++f)
      mesh->boundary_quads().push_back({{f, f + 1, f + 2, f + 3}, SW::Boundary_tag::LINKING_SIDE, 0, f});
    benchmark::DoNotOptimize(mesh->points().data());
    benchmark::DoNotOptimize(mesh->hexahedra().data());
    benchmark::DoNotOptimize(mesh->boundary_quads().data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    mesh.reset();
    state.ResumeTiming();
  }
  set_counters(state, in);
}

void BM_compute_layers(benchmark::State& state)
{
  const Input& in = input(state.range(0));
  for(auto _ : state)
  {
    std::vector<Point_3> points;
    auto reports = SW::compute_layers(in.levels, in.loop_node_to_cap_node, in.cap.points, in.target_nodes, points, K());
    benchmark::DoNotOptimize(points.data());
    benchmark::DoNotOptimize(reports.data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    std::vector<Point_3>().swap(points);
    state.ResumeTiming();
  }
  set_counters(state, in);
}

void BM_assemble_hexahedra(benchmark::State& state)
{
  const Input& in = input(state.range(0));
  Hex_mesh mesh;
  SW::compute_layers(in.levels, in.loop_node_to_cap_node, in.cap.points, in.target_nodes, mesh.points(), K());
  for(auto _ : state)
  {
    const bool reversed = SW::assemble_hexahedra(in.cap, in.m(), in.side_patch_of_edge, mesh, K());
    benchmark::DoNotOptimize(reversed);
    benchmark::DoNotOptimize(mesh.hexahedra().data());
    benchmark::DoNotOptimize(mesh.boundary_quads().data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    std::vector<Hex_mesh::Hexahedron>().swap(mesh.hexahedra());
    std::vector<Hex_mesh::Boundary_quad>().swap(mesh.boundary_quads());
    state.ResumeTiming();
  }
  set_counters(state, in);
}

// Both stages into a fresh Hexahedral_mesh_3, as Sweep_mesher_3::mesh() runs them.
void BM_layers_and_hexahedra(benchmark::State& state)
{
  const Input& in = input(state.range(0));
  for(auto _ : state)
  {
    std::unique_ptr<Hex_mesh> mesh(new Hex_mesh);
    auto reports = SW::compute_layers(in.levels, in.loop_node_to_cap_node, in.cap.points, in.target_nodes, mesh->points(), K());
    const bool reversed = SW::assemble_hexahedra(in.cap, in.m(), in.side_patch_of_edge, *mesh, K());
    benchmark::DoNotOptimize(reversed);
    benchmark::DoNotOptimize(reports.data());
    benchmark::DoNotOptimize(mesh->hexahedra().data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    mesh.reset();
    state.ResumeTiming();
  }
  set_counters(state, in);
}

void register_sizes(benchmark::internal::Benchmark* b)
{
  for(const auto& s : sizes()) b->Arg(s.first);
  b->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_copy_baseline)->Apply(register_sizes);
BENCHMARK(BM_output_write_baseline)->Apply(register_sizes);
BENCHMARK(BM_compute_layers)->Apply(register_sizes);
BENCHMARK(BM_assemble_hexahedra)->Apply(register_sizes);
BENCHMARK(BM_layers_and_hexahedra)->Apply(register_sizes);

std::size_t current_rss_bytes()
{
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

std::size_t peak_rss_bytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return std::size_t(usage.ru_maxrss) * 1024; // kilobytes on Linux
}

// One run of both stages at one size, in its own process so that the peak is this size's.
int peak_memory_mode(long hexahedra)
{
  if(!sizes().count(hexahedra))
  {
    std::fprintf(stderr, "--peak_memory: unknown size %ld (use one of 1000 10000 100000 1000000 10000000)\n", hexahedra);
    return 2;
  }
  const Input& in = input(hexahedra);
  const std::size_t rss_before = current_rss_bytes(), peak_before = peak_rss_bytes();
  Hex_mesh mesh;
  SW::compute_layers(in.levels, in.loop_node_to_cap_node, in.cap.points, in.target_nodes, mesh.points(), K());
  const std::size_t peak_after_layers = peak_rss_bytes();
  SW::assemble_hexahedra(in.cap, in.m(), in.side_patch_of_edge, mesh, K());
  const std::size_t peak_after = peak_rss_bytes();
  if(mesh.number_of_hexahedra() != in.hexahedra() || mesh.boundary_quads().size() != in.boundary_quads() ||
     mesh.number_of_vertices() != in.layer_points())
  {
    std::fprintf(stderr, "unexpected output sizes\n");
    return 1;
  }
  // FNV-1a over the coordinates, cells and boundary quads: compares two builds of the stages.
  std::uint64_t checksum = 1469598103934665603ull;
  const auto mix = [&checksum](const void* data, std::size_t bytes) {
    for(std::size_t b = 0; b < bytes; ++b) checksum = (checksum ^ static_cast<const unsigned char*>(data)[b]) * 1099511628211ull;
  };
  for(const Point_3& p : mesh.points())
    for(int c = 0; c < 3; ++c) { const double x = p[c]; mix(&x, sizeof x); }
  for(const auto& h : mesh.hexahedra()) mix(h.data(), sizeof h);
  for(const auto& q : mesh.boundary_quads())
  {
    mix(q.vertices.data(), sizeof q.vertices);
    mix(&q.tag, sizeof q.tag);
    mix(&q.patch, sizeof q.patch);
    mix(&q.hexahedron, sizeof q.hexahedron);
  }
  const std::size_t capacity_bytes = mesh.points().capacity() * sizeof(Point_3) +
                                     mesh.hexahedra().capacity() * sizeof(Hex_mesh::Hexahedron) +
                                     mesh.boundary_quads().capacity() * sizeof(Hex_mesh::Boundary_quad);
  std::printf("hexahedra=%zu inner_nodes=%zu layer_points=%zu boundary_quads=%zu m=%zu cap_nodes=%zu cap_quads=%zu "
              "loop_nodes=%zu output_bytes=%zu output_capacity_bytes=%zu rss_before=%zu peak_before=%zu "
              "peak_after_layers=%zu peak_after=%zu checksum=%016llx\n",
              in.hexahedra(), in.inner_nodes(), in.layer_points(), in.boundary_quads(), in.m(), in.N(), in.F(),
              in.loop_nodes(), in.output_bytes(), capacity_bytes, rss_before, peak_before, peak_after_layers, peak_after,
              static_cast<unsigned long long>(checksum));
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  for(int i = 1; i < argc; ++i)
    if(std::strncmp(argv[i], "--peak_memory=", 14) == 0) return peak_memory_mode(std::atol(argv[i] + 14));
  benchmark::Initialize(&argc, argv);
  if(benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
