// SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
// aggjkr-build: initial structures of the hierarchical-granular-pile model
// (doc/model.rst section 4) as LAMMPS data files for atom_style sphere.
//
//   aggjkr-build cpe  --r-agg N [--radius R] [--phi-agg 0.5] [--seed S] --out FILE
//   aggjkr-build rbd  --n-spheres N --r-agg N [--box 12] [--seed S] --out FILE
//   aggjkr-build pile --n-agg N|paper --r-agg N [--box 12] [--phi-agg 0.5] [--radius R]
//                     [--seed S] --out FILE
//   common: [--density 1000] [--E E] [--nu NU] [--gamma GAMMA] (AggJKR::ICE by default)
//
// Sizes: --r-agg in grain radii, --radius in metres (SI), --box in r_agg.
// Deterministic: the same arguments give a byte-identical file.

#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>
#include <unistd.h>

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double FCC_MAX_PHI = 0.74048;    // pi / (3 sqrt 2)

struct Vec {
  double x, y, z;
};

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------- random

// splitmix64: small, fast and the same on every platform (std::shuffle and
// the std distributions are not)
struct Random {
  uint64_t state;
  explicit Random(uint64_t seed) : state(seed) {}
  uint64_t next()
  {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }    // [0,1)
  uint64_t below(uint64_t n)    // unbiased in [0, n)
  {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t v;
    do v = next();
    while (v >= limit);
    return v % n;
  }
};

// ---------------------------------------------------------------- options

// The paper's pile: 200 aggregates in a box 12 r_agg wide. A reduced pile
// keeps N_agg / (L_x / r_agg)^2 = 200/144, so that its solid height (at
// phi_str = 1) stays 5.82 r_agg, about three aggregates deep; a thinner pile
// is one or two layers in stage 2, where the mean-field P_S2 cannot apply.
constexpr double PAPER_N_AGG = 200, PAPER_BOX = 12;
constexpr long PAPER_ASPECT = -2;    // --n-agg paper, resolved against --box
// the largest aggregate (grain radii) and box side (r_agg) the builder takes
constexpr double MAX_R_AGG = 1000.0, MAX_BOX = 1000.0;

struct Options {
  std::string mode, out;
  double r_agg = 0, radius = 1e-7, phi_agg = 0.5, box = 12, density = 1000;
  // the grains' elastic constants and adhesion; the ice of the pair's
  // potentials/ice.aggjkr unless given (damping plays no part here)
  AggJKR::Material material = AggJKR::ICE;
  long n_spheres = -1, n_agg = -1;
  uint64_t seed = 1;
};

double parse_number(const std::string &opt, const char *text)
{
  char *end = nullptr;
  const double v = std::strtod(text, &end);
  if (!text[0] || *end) throw Failure("option " + opt + " needs a number, got '" + text + "'");
  return v;
}

Options parse(int argc, char **argv)
{
  if (argc < 2) throw Failure("missing mode: use cpe, rbd or pile (see --help)");
  Options o;
  o.mode = argv[1];
  if (o.mode != "cpe" && o.mode != "rbd" && o.mode != "pile")
    throw Failure("unknown mode '" + o.mode + "': use cpe, rbd or pile");
  for (int i = 2; i < argc; i++) {
    const std::string opt = argv[i];
    if (i + 1 >= argc) throw Failure("option " + opt + " needs a value");
    const char *val = argv[++i];
    if (opt == "--out") o.out = val;
    else if (opt == "--r-agg") o.r_agg = parse_number(opt, val);
    else if (opt == "--radius") o.radius = parse_number(opt, val);
    else if (opt == "--phi-agg" && o.mode != "rbd") o.phi_agg = parse_number(opt, val);
    else if (opt == "--box" && o.mode != "cpe") o.box = parse_number(opt, val);
    else if (opt == "--density") o.density = parse_number(opt, val);
    else if (opt == "--E") o.material.E = parse_number(opt, val);
    else if (opt == "--nu") o.material.nu = parse_number(opt, val);
    else if (opt == "--gamma") o.material.gamma = parse_number(opt, val);
    else if (opt == "--n-spheres" && o.mode == "rbd") o.n_spheres = std::lround(parse_number(opt, val));
    else if (opt == "--n-agg" && o.mode == "pile")
      o.n_agg = std::string(val) == "paper" ? PAPER_ASPECT : std::lround(parse_number(opt, val));
    else if (opt == "--seed") {
      const double s = parse_number(opt, val);
      if (s < 0 || s != std::floor(s)) throw Failure("--seed needs a non-negative integer");
      o.seed = (uint64_t) s;
    } else
      throw Failure("unknown option '" + opt + "' for mode " + o.mode);
  }
  if (o.out.empty()) throw Failure("--out FILE is required");
  if (!(o.r_agg > 0)) throw Failure("--r-agg must be > 0 (aggregate radius in grain radii)");
  // a CPE aggregate of r_agg grain radii holds about phi_agg r_agg^3 grains:
  // 1000 r is 5e8 of them, beyond any data file LAMMPS would read here
  if (!(o.r_agg <= MAX_R_AGG))
    throw Failure("--r-agg must be at most 1000 (about 5e8 grains per aggregate)");
  if (!(o.radius > 0 && std::isfinite(o.radius)))
    throw Failure("--radius must be a finite number > 0 (grain radius in metres)");
  if (!(o.density > 0 && std::isfinite(o.density)))
    throw Failure("--density must be a finite number > 0");
  // the pair's rules: a material pair aggjkr would refuse is refused here
  const std::string problem = AggJKR::material_problem(o.material);
  if (!problem.empty()) throw Failure("material: " + problem);
  // and the contact of two grains of this size: the law's range
  // (aggjkr_material.h), as the pair checks it at its first run
  const double rstar = AggJKR::reduced_radius(o.radius, o.radius);
  const std::string range = AggJKR::contact_problem(
      AggJKR::make_contact(rstar, AggJKR::mix(o.material, o.material).estar, o.material.gamma,
                           0.0),
      rstar, 2.0 * o.radius, 0.0);
  if (!range.empty()) throw Failure("material and --radius: " + range);
  if (o.mode != "rbd" && !(o.phi_agg > 0 && o.phi_agg <= FCC_MAX_PHI))
    throw Failure("--phi-agg must lie in (0, 0.7405], the close-packing limit");
  if (o.mode != "cpe" && !(o.box > 4))
    throw Failure("--box must exceed 4 (box side in r_agg; spheres must not meet two images)");
  if (o.mode != "cpe" && !(o.box <= MAX_BOX))
    throw Failure("--box must be at most 1000 (box side in r_agg)");
  if (o.mode == "rbd" && o.n_spheres < 1) throw Failure("--n-spheres must be >= 1");
  if (o.mode == "pile" && o.n_agg == PAPER_ASPECT)
    o.n_agg = std::max(1L, std::lround(PAPER_N_AGG / (PAPER_BOX * PAPER_BOX) * o.box * o.box));
  if (o.mode == "pile" && o.n_agg < 1) throw Failure("--n-agg must be >= 1 (or 'paper')");
  return o;
}

// ---------------------------------------------------------------- CPE

struct Aggregate {
  std::vector<Vec> grains;    // relative to the centre, metres
  long sites = 0;             // lattice sites before extraction
  double mean_z = 0, interior_z = 0;
  long interior = 0;
};

// fcc lattice in doubled integer coordinates (p+q+s even), nearest
// neighbour distance d: one site per (p,q,s), position (d/sqrt2) (p,q,s)
Aggregate make_cpe(const Options &o, Random &rng)
{
  const double r = o.radius;
  const AggJKR::Contact c = AggJKR::make_contact(
      AggJKR::reduced_radius(r, r), AggJKR::mix(o.material, o.material).estar, o.material.gamma, 0.0);
  const double d = 2.0 * r - c.delta0;    // equilibrium neighbour distance
  const double h = d / std::sqrt(2.0);    // spacing of the doubled grid
  const double R = o.r_agg * r;
  const double rmax = R - r;              // centres within r_agg - r
  const long target = std::lround(o.phi_agg * o.r_agg * o.r_agg * o.r_agg);
  if (rmax <= 0) throw Failure("--r-agg must exceed 1 grain radius");

  const int n = (int) std::ceil(rmax / h) + 1;
  const int side = 2 * n + 1;
  std::vector<int> index((size_t) side * side * side, -1);
  auto at = [&](int p, int q, int s) -> int & {
    return index[((size_t) (p + n) * side + (q + n)) * side + (s + n)];
  };
  std::vector<std::array<int, 3>> sites;
  for (int p = -n; p <= n; p++)
    for (int q = -n; q <= n; q++)
      for (int s = -n; s <= n; s++) {
        if ((p + q + s) & 1) continue;
        const double rr = h * std::sqrt((double) p * p + (double) q * q + (double) s * s);
        if (rr <= rmax * (1.0 + 1e-12)) sites.push_back({p, q, s});
      }
  Aggregate agg;
  agg.sites = (long) sites.size();
  if (agg.sites < target)
    throw Failure("aggregate too small: r_agg = " + std::to_string(o.r_agg) + " r holds " +
                  std::to_string(agg.sites) + " lattice sites wholly inside, fewer than the " +
                  std::to_string(target) + " grains phi_agg needs; use a larger --r-agg or a "
                  "smaller --phi-agg");

  // random extraction: a partial Fisher-Yates shuffle keeps 'target' sites
  for (long k = 0; k < target; k++) {
    const long m = k + (long) rng.below((uint64_t) (agg.sites - k));
    std::swap(sites[k], sites[m]);
  }
  sites.resize(target);
  std::sort(sites.begin(), sites.end());    // lattice order: a tidy file
  for (size_t k = 0; k < sites.size(); k++) at(sites[k][0], sites[k][1], sites[k][2]) = (int) k;

  static const int nb[12][3] = {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0},
                                {1, 0, 1}, {1, 0, -1}, {-1, 0, 1}, {-1, 0, -1},
                                {0, 1, 1}, {0, 1, -1}, {0, -1, 1}, {0, -1, -1}};
  long zsum = 0, zint = 0;
  agg.grains.reserve(sites.size());
  for (const auto &st : sites) {
    int z = 0;
    for (const auto &dv : nb) {
      const int p = st[0] + dv[0], q = st[1] + dv[1], s = st[2] + dv[2];
      if (std::abs(p) <= n && std::abs(q) <= n && std::abs(s) <= n && at(p, q, s) >= 0) z++;
    }
    const Vec g{h * st[0], h * st[1], h * st[2]};
    zsum += z;
    if (std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z) < R - 3.0 * r) {
      zint += z;
      agg.interior++;
    }
    agg.grains.push_back(g);
  }
  agg.mean_z = (double) zsum / (double) target;
  agg.interior_z = agg.interior ? (double) zint / (double) agg.interior : 0.0;
  return agg;
}

// uniform random rotation (Shoemake's quaternion method)
void rotate_randomly(std::vector<Vec> &v, Random &rng)
{
  const double u1 = rng.uniform(), u2 = 2 * PI * rng.uniform(), u3 = 2 * PI * rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3), z = b * std::cos(u3);
  const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  for (Vec &p : v) {
    const Vec q{m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z,
                m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
                m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z};
    p = q;
  }
}

// ---------------------------------------------------------------- RBD

struct Packing {
  std::vector<Vec> centres;    // x, y in [0, L), z above the floor
  double L = 0, R = 0;
  double mean_contacts = 0;
};

Packing make_rbd(long count, double R, double L, Random &rng)
{
  Packing pk;
  pk.L = L;
  pk.R = R;
  pk.centres.reserve(count);
  // columns of placed spheres on a grid of cell >= 2R for the search
  const int nc = std::max(1, (int) std::floor(L / (2 * R)));
  const double cell = L / nc;
  std::vector<std::vector<int>> grid((size_t) nc * nc);
  const double D2 = 4 * R * R;
  std::vector<int> contacts(count, 0);
  for (long k = 0; k < count; k++) {
    const double x = L * rng.uniform(), y = L * rng.uniform();
    const int cx = (int) (x / cell), cy = (int) (y / cell);
    double zstop = R;    // the floor
    int hit = -1;
    // the highest point where the falling sphere meets placed sphere j
    auto consider = [&](int j) {
      double dx = x - pk.centres[j].x, dy = y - pk.centres[j].y;
      dx -= L * std::round(dx / L);    // nearest periodic image
      dy -= L * std::round(dy / L);
      const double h2 = dx * dx + dy * dy;
      if (h2 >= D2) return;
      const double z = pk.centres[j].z + std::sqrt(D2 - h2);
      if (z > zstop) {
        zstop = z;
        hit = j;
      }
    };
    if (nc >= 3) {
      for (int ix = -1; ix <= 1; ix++)
        for (int iy = -1; iy <= 1; iy++) {
          const int gx = ((cx + ix) % nc + nc) % nc, gy = ((cy + iy) % nc + nc) % nc;
          for (int j : grid[(size_t) gx * nc + gy]) consider(j);
        }
    } else {    // tiny boxes: a 3x3 stencil would wrap onto itself, search all
      for (long j = 0; j < k; j++) consider((int) j);
    }
    pk.centres.push_back({x, y, zstop});
    grid[(size_t) cx * nc + cy].push_back((int) k);
    if (hit >= 0) {
      contacts[k]++;
      contacts[hit]++;
    }
  }
  long sum = 0;
  for (int c : contacts) sum += c;
  pk.mean_contacts = (double) sum / (double) count;
  return pk;
}

// ---------------------------------------------------------------- output

// Appends numbers with the shortest round-trip text (std::to_chars): exact
// positions at a fraction of printf's cost for the 26-million-grain pile.
struct Writer {
  std::FILE *fp;
  std::string buf;
  explicit Writer(std::FILE *f) : fp(f) { buf.reserve(1 << 22); }
  void flush()
  {
    if (!buf.empty() && std::fwrite(buf.data(), 1, buf.size(), fp) != buf.size())
      throw Failure("write failed (disk full?)");
    buf.clear();
  }
  Writer &operator<<(const std::string &s) { buf += s; return *this; }
  Writer &operator<<(const char *s) { buf += s; return *this; }
  Writer &operator<<(char ch) { buf += ch; return *this; }
  Writer &num(double v)
  {
    char tmp[32];
    auto res = std::to_chars(tmp, tmp + sizeof(tmp), v);
    buf.append(tmp, res.ptr);
    return *this;
  }
  Writer &num(long v)
  {
    char tmp[24];
    auto res = std::to_chars(tmp, tmp + sizeof(tmp), v);
    buf.append(tmp, res.ptr);
    return *this;
  }
  void maybe_flush() { if (buf.size() > (1 << 22) - 512) flush(); }
};

// The file appears only when complete: written under a temporary name, then
// renamed; on any error the temporary is removed.
struct OutputFile {
  std::string path, tmp;
  std::FILE *fp = nullptr;
  explicit OutputFile(const std::string &p) : path(p), tmp(p + ".tmp." + std::to_string(getpid()))
  {
    fp = std::fopen(tmp.c_str(), "wb");
    if (!fp) throw Failure("cannot write '" + path + "': " + std::strerror(errno));
  }
  void commit()
  {
    if (std::fclose(fp) != 0) {
      fp = nullptr;
      throw Failure("cannot write '" + path + "': " + std::strerror(errno));
    }
    fp = nullptr;
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw Failure("cannot create '" + path + "': " + std::strerror(errno));
  }
  ~OutputFile()
  {
    if (fp) {
      std::fclose(fp);
      std::remove(tmp.c_str());
    }
  }
};

struct Box {
  double lo[3], hi[3];
};

// the arguments that define the structure (not --out), for the file's title
std::string command_line(int argc, char **argv)
{
  std::string s = "aggjkr-build";
  for (int i = 1; i < argc; i++) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      i++;
      continue;
    }
    s += std::string(" ") + argv[i];
  }
  return s;
}

// Grains of aggregate k are written by 'emit(k, callback)'; each aggregate is
// one molecule. Positions are wrapped into the periodic x/y box with image
// flags so that every aggregate is whole when unwrapped.
template <class Emit>
void write_data(const std::string &path, const std::string &title, long natoms, long nagg,
                long per_agg, const Box &box, bool periodic_xy, double diameter,
                double density, Emit emit)
{
  OutputFile out(path);
  Writer w(out.fp);
  w << "LAMMPS data file: " << title << "\n\n";
  w.num(natoms) << " atoms\n1 atom types\n\n";
  const char *axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; d++) {
    w.num(box.lo[d]) << ' ';
    w.num(box.hi[d]) << ' ' << axis[d] << "lo " << axis[d] << "hi\n";
  }
  w << "\nAtoms # sphere\n\n";
  const double L[2] = {box.hi[0] - box.lo[0], box.hi[1] - box.lo[1]};
  long id = 0;
  for (long k = 0; k < nagg; k++) {
    emit(k, [&](const Vec &g) {
      double p[3] = {g.x, g.y, g.z};
      long img[3] = {0, 0, 0};
      if (periodic_xy)
        for (int d = 0; d < 2; d++) {
          const double f = std::floor((p[d] - box.lo[d]) / L[d]);
          img[d] = (long) f;
          p[d] -= f * L[d];
          if (p[d] >= box.hi[d]) p[d] = box.lo[d];    // round-off at the edge
        }
      w.num(++id) << " 1 ";
      w.num(diameter) << ' ';
      w.num(density) << ' ';
      w.num(p[0]) << ' ';
      w.num(p[1]) << ' ';
      w.num(p[2]) << ' ';
      w.num(img[0]) << ' ';
      w.num(img[1]) << ' ';
      w.num(img[2]) << '\n';
      w.maybe_flush();
    });
  }
  if (id != natoms) throw Failure("internal error: atom count mismatch");
  w << "\nMolecules\n\n";
  for (long i = 1; i <= natoms; i++) {
    w.num(i) << ' ';
    w.num((i - 1) / per_agg + 1) << '\n';
    w.maybe_flush();
  }
  w.flush();
  out.commit();
}

// ---------------------------------------------------------------- modes

int run_cpe(const Options &o, const std::string &cmd)
{
  Random rng(o.seed);
  const Aggregate agg = make_cpe(o, rng);
  const double R = o.r_agg * o.radius;
  const double half = R + 2 * o.radius;
  const Box box{{-half, -half, -half}, {half, half, half}};
  const long n = (long) agg.grains.size();
  write_data(o.out, "CPE aggregate (" + cmd + ")", n, 1, n, box, false, 2 * o.radius, o.density,
             [&](long, auto put) { for (const Vec &g : agg.grains) put(g); });
  const double phi = n * std::pow(o.radius / R, 3);
  std::printf("cpe: %ld grains of %ld sites, phi_agg %.4f, mean coordination %.3f "
              "(interior %.3f over %ld grains; 12 N/N_sites = %.3f), box +-%.6g m -> %s\n",
              n, agg.sites, phi, agg.mean_z, agg.interior_z, agg.interior,
              12.0 * n / agg.sites, half, o.out.c_str());
  return 0;
}

int run_rbd(const Options &o, const std::string &cmd)
{
  Random rng(o.seed);
  const double R = o.r_agg * o.radius, L = o.box * R;
  const Packing pk = make_rbd(o.n_spheres, R, L, rng);
  double ztop = 0;
  for (const Vec &c : pk.centres) ztop = std::max(ztop, c.z + R);
  const Box box{{0, 0, 0}, {L, L, ztop}};
  write_data(o.out, "RBD packing of spheres (" + cmd + ")", o.n_spheres, o.n_spheres, 1, box,
             true, 2 * R, o.density,
             [&](long k, auto put) { put(pk.centres[k]); });
  {
    OutputFile txt(o.out + ".centres.txt");
    Writer w(txt.fp);
    w << "# RBD sphere centres (m): x y z; sphere radius ";
    w.num(R) << ", box " ;
    w.num(L) << " x ";
    w.num(L) << " periodic in x and y, floor z = 0\n";
    for (const Vec &c : pk.centres) {
      w.num(c.x) << ' ';
      w.num(c.y) << ' ';
      w.num(c.z) << '\n';
    }
    w.flush();
    txt.commit();
  }
  const double phi = o.n_spheres * 4.0 / 3.0 * PI * R * R * R / (L * L * ztop);
  std::printf("rbd: %ld spheres of radius %.6g m, phi_str %.4f (whole box), mean contacts %.3f, "
              "box %.6g x %.6g x %.6g m -> %s (+ .centres.txt)\n",
              o.n_spheres, R, phi, pk.mean_contacts, L, L, ztop, o.out.c_str());
  return 0;
}

int run_pile(const Options &o, const std::string &cmd)
{
  Random rng(o.seed);
  const double R = o.r_agg * o.radius, L = o.box * R;
  const Packing pk = make_rbd(o.n_agg, R, L, rng);
  // per-aggregate seeds drawn up front: aggregate k does not depend on how
  // the others were generated
  std::vector<uint64_t> seeds(o.n_agg);
  for (auto &s : seeds) s = rng.next();
  Random probe(seeds[0]);
  const long per = (long) make_cpe(o, probe).grains.size();
  double ztop = 0;
  for (const Vec &c : pk.centres) ztop = std::max(ztop, c.z + R);
  const Box box{{0, 0, 0}, {L, L, ztop}};
  double zsum = 0;
  write_data(o.out, "hierarchical pile of CPE aggregates (" + cmd + ")", per * o.n_agg, o.n_agg,
             per, box, true, 2 * o.radius, o.density, [&](long k, auto put) {
               Random arng(seeds[k]);
               Aggregate agg = make_cpe(o, arng);
               rotate_randomly(agg.grains, arng);
               zsum += agg.mean_z;
               const Vec c = pk.centres[k];
               for (const Vec &g : agg.grains) put(Vec{c.x + g.x, c.y + g.y, c.z + g.z});
             });
  const double phi = per * o.n_agg * 4.0 / 3.0 * PI * std::pow(o.radius, 3) / (L * L * ztop);
  // the pile's height at phi_str = 1 (spheres of r_agg filling the box
  // bottom), against the paper's 200 / 12^2 aspect
  const double solid_height = o.n_agg * 4.0 / 3.0 * PI / (o.box * o.box);
  const double paper_height = PAPER_N_AGG * 4.0 / 3.0 * PI / (PAPER_BOX * PAPER_BOX);
  std::printf("pile: %ld grains in %ld aggregates of %ld, phi %.4f, phi_str %.4f, mean "
              "coordination %.3f, box %.6g x %.6g x %.6g m -> %s\n",
              per * o.n_agg, o.n_agg, per, phi, phi / o.phi_agg, zsum / o.n_agg, L, L, ztop,
              o.out.c_str());
  std::printf("pile: solid height at phi_str = 1: %.3f r_agg (%.2f aggregate diameters; the "
              "paper's pile: %.3f r_agg)\n",
              solid_height, solid_height / 2, paper_height);
  if (solid_height < 0.85 * paper_height)
    std::printf("pile: warning: thinner than the paper's aspect (N_agg / box^2 = 200/144); in "
                "stage 2 it is under %.1f aggregate layers and the mean-field P_S2 does not "
                "apply. --n-agg paper sizes N_agg from --box\n",
                solid_height / 2);
  return 0;
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::printf(
        "usage:\n"
        "  aggjkr-build cpe  --r-agg N [--radius R] [--phi-agg 0.5] [--seed S] --out FILE\n"
        "  aggjkr-build rbd  --n-spheres N --r-agg N [--box 12] [--seed S] --out FILE\n"
        "  aggjkr-build pile --n-agg N|paper --r-agg N [--box 12] [--phi-agg 0.5] [--radius R]\n"
        "                    [--seed S] --out FILE\n"
        "                    (--n-agg paper: 200/144 box^2 aggregates, the paper's aspect)\n"
        "  common: [--density 1000] [--E %g] [--nu %g] [--gamma %g] (ice)\n"
        "--r-agg in grain radii, --radius in m, --box in r_agg (L_x = L_y = box r_agg).\n",
        AggJKR::ICE.E, AggJKR::ICE.nu, AggJKR::ICE.gamma);
    return 0;
  }
  try {
    const Options o = parse(argc, argv);
    const std::string cmd = command_line(argc, argv);
    if (o.mode == "cpe") return run_cpe(o, cmd);
    if (o.mode == "rbd") return run_rbd(o, cmd);
    return run_pile(o, cmd);
  } catch (const Failure &e) {
    std::fprintf(stderr, "aggjkr-build: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc &) {
    std::fprintf(stderr, "aggjkr-build: error: out of memory\n");
    return 1;
  } catch (const std::exception &e) {    // e.g. a container asked for more than it can hold
    std::fprintf(stderr, "aggjkr-build: error: the structure asked for cannot be built (%s)\n",
                 e.what());
    return 1;
  }
}
