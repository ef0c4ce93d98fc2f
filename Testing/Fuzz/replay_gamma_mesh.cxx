// Deterministic replay of the Gamma fuzz entry point (runs in ctest with any compiler): valid
// seed files of every version and storage, then seeded mutations of them (bit flips, random
// bytes, interesting words, truncations, insertions, deletions, duplicated chunks, token swaps).
// `replay_gamma_mesh --write-seeds DIR` writes the seeds as a libFuzzer corpus.
// Every input is copied into an exactly-sized heap buffer so that sanitizers see any overread.
#include "io/GammaMesh.h"
#include "io/GammaSolution.h"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{
using namespace metricalign;

std::vector<std::string> seeds()
{
  GammaMesh m;
  m.vertices = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.5, 0.5, 0.5) };
  m.vertexRefs = { 1, 2, 3, 4, 5 };
  m.tets = { { { 0, 1, 2, 3 } }, { { 1, 2, 3, 4 } } };
  m.tetRefs = { 7, 8 };
  m.triangles = { { { 0, 2, 1 } }, { { 0, 1, 3 } } };
  m.triangleRefs = { 10, 11 };
  m.edges = { { { 0, 1 } }, { { 0, 2 } } };
  m.edgeRefs = { 20, 21 };
  m.corners = { 0 };
  m.ridges = { 0, 1 };
  GammaSolution s;
  s.types = { GammaScalar, GammaSymmetricTensor };
  s.numVertices = 2;
  s.values = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14 };
  std::vector<std::string> out;
  for (bool binary : { false, true })
  {
    for (int version = 1; version <= 4; ++version)
    {
      std::string bytes, error;
      if (!formatGammaMesh(m, { binary, version }, bytes, error))
      {
        std::cerr << "seed: " << error << "\n";
        std::exit(1);
      }
      out.push_back(bytes);
      if (!formatGammaSolution(s, { binary, version }, bytes, error))
      {
        std::cerr << "seed: " << error << "\n";
        std::exit(1);
      }
      out.push_back(bytes);
    }
  }
  out.push_back("MeshVersionFormatted 2\n# comment\nDimension\n3\nVertices\n2\n0 0 0 1\n1 0 0 1\n"
                "RequiredVertices\n1\n1\nEdges\n1\n1 2 3\nNormals 1\n0 0 1\nEnd\n");
  return out;
}

std::string mutate(const std::string& seed, std::mt19937_64& rng)
{
  std::string b = seed;
  auto pick = [&rng](std::size_t n)
  { return n == 0 ? std::size_t(0) : static_cast<std::size_t>(rng() % n); };
  const int rounds = 1 + static_cast<int>(rng() % 3);
  for (int r = 0; r < rounds; ++r)
  {
    switch (rng() % 8)
    {
      case 0: // flip one bit
        if (!b.empty())
          b[pick(b.size())] ^= static_cast<char>(1u << (rng() % 8));
        break;
      case 1: // random byte
        if (!b.empty())
          b[pick(b.size())] = static_cast<char>(rng() & 0xffu);
        break;
      case 2: // an interesting 32-bit word at a word boundary
      {
        static const std::uint32_t words[] = { 0u, 1u, 2u, 3u, 4u, 54u, 62u, 0x7fffffffu,
          0x80000000u, 0xffffffffu, 0x10000u, 1000000u };
        if (b.size() >= 4)
        {
          const std::size_t at = pick(b.size() / 4) * 4;
          const std::uint32_t w = words[rng() % (sizeof words / sizeof words[0])];
          for (std::size_t i = 0; i < 4 && at + i < b.size(); ++i)
            b[at + i] = static_cast<char>((w >> (8 * i)) & 0xffu);
        }
        break;
      }
      case 3: // truncate
        b.resize(pick(b.size() + 1));
        break;
      case 4: // insert random bytes
      {
        const std::size_t at = pick(b.size() + 1);
        std::string extra(1 + pick(8), '\0');
        for (char& c : extra)
          c = static_cast<char>(rng() & 0xffu);
        b.insert(at, extra);
        break;
      }
      case 5: // delete a range
        if (!b.empty())
        {
          const std::size_t at = pick(b.size());
          b.erase(at, 1 + pick(16));
        }
        break;
      case 6: // duplicate a chunk
        if (!b.empty())
        {
          const std::size_t at = pick(b.size());
          const std::string chunk = b.substr(at, 1 + pick(32));
          b.insert(pick(b.size() + 1), chunk);
        }
        break;
      default: // text-level changes: digits and keywords
      {
        static const char* tokens[] = { " 0 ", " -1 ", " 99999999999 ", " 2147483648 ", "End",
          "Vertices", "Tetrahedra", "SolAtVertices", " nan ", " 1e999 ", "\n#", "Dimension 2" };
        const char* t = tokens[rng() % (sizeof tokens / sizeof tokens[0])];
        b.insert(pick(b.size() + 1), t);
        break;
      }
    }
  }
  return b;
}

void run(const std::string& input)
{
  // Exactly-sized copy: the buffer ends where the input ends.
  std::unique_ptr<std::uint8_t[]> copy(new std::uint8_t[input.size() + (input.empty() ? 1 : 0)]);
  std::copy(input.begin(), input.end(), copy.get());
  LLVMFuzzerTestOneInput(copy.get(), input.size());
}
} // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> base = seeds();
  if (argc > 2 && std::string(argv[1]) == "--write-seeds")
  {
    // A starting corpus for libFuzzer: fuzz_gamma_mesh DIR
    for (std::size_t i = 0; i < base.size(); ++i)
    {
      std::string error;
      if (!writeGammaFileBytes(std::string(argv[2]) + "/seed" + std::to_string(i), base[i], error))
      {
        std::cerr << error << "\n";
        return 1;
      }
    }
    return 0;
  }
  const long iterations = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 4000;
  for (const std::string& seed : base)
  {
    run(seed);
    for (std::size_t n = 0; n < seed.size(); ++n)
    {
      run(seed.substr(0, n));
    }
  }
  std::mt19937_64 rng(20261214);
  long parsed = 0;
  for (long i = 0; i < iterations; ++i)
  {
    const std::string input = mutate(base[static_cast<std::size_t>(i) % base.size()], rng);
    run(input);
    GammaMesh mesh;
    GammaSolution solution;
    std::string error;
    parsed += parseGammaMesh(input.data(), input.size(), mesh, error) ||
        parseGammaSolution(input.data(), input.size(), solution, error)
      ? 1
      : 0;
  }
  std::cout << "replayed " << base.size() << " seeds with every truncation and " << iterations
            << " mutations; " << parsed << " mutated inputs still parsed\n";
  return 0;
}
