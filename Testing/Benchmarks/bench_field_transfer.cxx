// Field transfer speed: 1M target points (random, so the Morton order matters) located in a
// Kuhn-lattice source of ~0.4M tets, one thread; then the interpolation of a 3-component array
// and the cell transfer of 1M centroids. Prints seconds and rates.
#include "transfer/FieldTransfer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace metricalign;

namespace
{
double seconds(std::chrono::steady_clock::time_point a)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

TetMesh kuhn(int n)
{
  TetMesh mesh;
  const double h = 1.0 / n;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        mesh.points.push_back(Vec3(i * h, j * h, k * h));
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        auto c = [&](int b) { return id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)); };
        for (const auto& p : paths)
        {
          mesh.tets.push_back({ { c(0), c(p[0]), c(p[1]), c(7) } });
          if (signedVolume(mesh, static_cast<int>(mesh.tets.size()) - 1) < 0)
            std::swap(mesh.tets.back()[1], mesh.tets.back()[2]);
        }
      }
  return mesh;
}
} // namespace

int main(int argc, char** argv)
{
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const TetMesh source = kuhn(40);
  auto t0 = std::chrono::steady_clock::now();
  const BackgroundMesh bg(source, std::vector<Metric>(source.points.size(), Metric()));
  const double build = seconds(t0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> targets(count);
  for (Vec3& p : targets)
    p = Vec3(u(rng), u(rng), u(rng));
  std::vector<double> field(3 * source.points.size());
  for (std::size_t i = 0; i < source.points.size(); ++i)
  {
    field[3 * i] = source.points[i].x();
    field[3 * i + 1] = source.points[i].y() - source.points[i].z();
    field[3 * i + 2] = 1.0;
  }
  t0 = std::chrono::steady_clock::now();
  const TransferMap map = buildTransferMap(bg, targets, {});
  const double locate = seconds(t0);
  std::vector<double> out(3 * count);
  t0 = std::chrono::steady_clock::now();
  transferPointArray(map, field.data(), 3, out.data());
  const double interp = seconds(t0);
  double err = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    err = std::max(err, std::abs(out[3 * i] - targets[i].x()));
  t0 = std::chrono::steady_clock::now();
  const TransferMap cells = buildTransferMap(bg, {}, targets);
  const double cellLocate = seconds(t0);
  std::printf("source: %zu points, %zu tets (background build %.3f s)\n", source.points.size(),
    source.tets.size(), build);
  std::printf("point transfer of %zu random points, 1 thread: locate %.3f s + interpolate 3 "
              "components %.3f s = %.3f s (%.2f M points/s); max error on a linear field %.2g\n",
    count, locate, interp, locate + interp, count / (locate + interp) / 1e6, err);
  std::printf("cell transfer of %zu centroids: locate %.3f s\n", count, cellLocate);
  return 0;
}
