// The scene schema: which keys each part of a scene has, their defaults and their rules. Reading
// and checking single values is scene_reader.cpp's work, geometric values scene_shapes.cpp's,
// --set overrides scene_override.cpp's.
#include "flotsam/io/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>

#include "flotsam/io/scene_bodies.hpp"
#include "flotsam/io/scene_document.hpp"
#include "flotsam/io/scene_override.hpp"
#include "flotsam/io/scene_reader.hpp"
#include "flotsam/io/scene_shapes.hpp"

namespace flotsam {

namespace {

using scene_yaml::Field;

// What every part of the scene needs to read its values.
struct Context {
  int dimensions = 3;
  std::filesystem::path folder;  // relative paths start here
};

FluidSpec read_fluid(const Field& f) {
  f.expect_map({"density", "bulk_modulus", "sound_speed", "artificial_viscosity",
                "density_diffusion", "kernel", "pressure_gradient_kernel", "body_continuity",
                "body_mirror_fill", "body_shifting", "body_pressure_gradient"});
  FluidSpec spec;
  spec.density = f["density"].positive_or(spec.density);
  const Field bulk = f["bulk_modulus"], sound = f["sound_speed"];
  if (bulk.exists() && sound.exists())
    sound.fail("give either bulk_modulus or sound_speed, not both (c = sqrt(K / density))");
  if (!bulk.exists() && !sound.exists())
    f.fail(
        "the fluid needs bulk_modulus (K, Pa) or sound_speed (c, m/s) for its equation of "
        "state; add one of them under 'fluid'");
  spec.sound_speed = sound.exists() ? sound.positive() : std::sqrt(bulk.positive() / spec.density);
  spec.artificial_viscosity = f["artificial_viscosity"].non_negative_or(spec.artificial_viscosity);
  spec.density_diffusion = f["density_diffusion"].non_negative_or(spec.density_diffusion);
  if (f["kernel"].exists())
    spec.kernel = f["kernel"].word<KernelKind>(
        {{"cubic-spline", KernelKind::CubicSpline}, {"wendland-c2", KernelKind::WendlandC2}});
  if (f["pressure_gradient_kernel"].exists())
    spec.pressure_kernel = f["pressure_gradient_kernel"].word<PressureKernelKind>(
        {{"anti-clustering", PressureKernelKind::AntiClustering},
         {"same", PressureKernelKind::Same}});
  if (f["body_continuity"].exists())
    spec.body_continuity = f["body_continuity"].word<BodyContinuityKind>(
        {{"mirrored-flow", BodyContinuityKind::MirroredFlow},
         {"mirrored-flow-shepard", BodyContinuityKind::MirroredFlowShepard},
         {"own-velocity", BodyContinuityKind::OwnVelocity},
         {"body-velocity", BodyContinuityKind::BodyVelocity}});
  if (const Field fill = f["body_mirror_fill"]; fill.exists()) {
    spec.body_mirror_fill = fill.boolean();
    const bool mirrored = spec.body_continuity == BodyContinuityKind::MirroredFlow ||
                          spec.body_continuity == BodyContinuityKind::MirroredFlowShepard;
    if (spec.body_mirror_fill && !mirrored)
      fill.fail("body_mirror_fill weights the mirrored flow's ghosts; it needs body_continuity "
                "mirrored-flow or mirrored-flow-shepard, not " +
                std::string(spec.body_continuity == BodyContinuityKind::OwnVelocity
                                ? "own-velocity"
                                : "body-velocity"));
  }
  if (const Field shifting = f["body_shifting"]; shifting.exists())
    spec.body_shifting = shifting.boolean();
  if (f["body_pressure_gradient"].exists())
    spec.body_pressure = f["body_pressure_gradient"].word<BodyPressureKind>(
        {{"difference", BodyPressureKind::Difference}, {"symmetric", BodyPressureKind::Symmetric}});
  return spec;
}

ResolutionSpec read_resolution(const Field& f) {
  f.expect_map({"dx", "h_over_dx", "body_dx_ratio"});
  ResolutionSpec spec;
  if (!f["dx"].exists())
    f["dx"].fail("resolution.dx is required: the fluid particle spacing in metres");
  spec.dx = f["dx"].positive();
  if (const Field h = f["h_over_dx"]; h.exists()) {
    spec.h_over_dx = h.number();
    if (!(spec.h_over_dx >= 1.0 && spec.h_over_dx <= 2.5))
      h.fail("h_over_dx must be in [1, 2.5], not " + scene_yaml::show(spec.h_over_dx) +
             "; the paper uses 1.3");
  }
  if (const Field r = f["body_dx_ratio"]; r.exists()) {
    spec.body_dx_ratio = r.number();
    if (!(spec.body_dx_ratio >= 0.5 && spec.body_dx_ratio <= 8.0))
      r.fail("body_dx_ratio (dx / dx_s) must be in [0.5, 8], not " +
             scene_yaml::show(spec.body_dx_ratio) + "; the paper uses 2");
  }
  return spec;
}

TimeSpec read_time(const Field& f) {
  f.expect_map({"start", "end", "cfl", "settle"});
  TimeSpec spec;
  spec.start = f["start"].number_or(spec.start);
  if (!f["end"].exists()) f["end"].fail("time.end is required: the time the run stops at [s]");
  spec.end = f["end"].number();
  if (!(spec.end > spec.start))
    f["end"].fail("time.end (" + scene_yaml::show(spec.end) + ") must be after time.start (" +
                  scene_yaml::show(spec.start) + ")");
  if (const Field cfl = f["cfl"]; cfl.exists()) {
    spec.cfl = cfl.number();
    if (!(spec.cfl > 0.0 && spec.cfl <= 1.0))
      cfl.fail("cfl must be in (0, 1], not " + scene_yaml::show(spec.cfl) + "; the paper uses 0.1");
  }
  if (const Field settle = f["settle"]; settle.exists()) {
    spec.settle = settle.number();
    if (!(spec.settle >= 0.0 && std::isfinite(spec.settle)))
      settle.fail("settle (the seconds the fluid settles before the start, bodies held) must "
                  "be 0 or more, not " +
                  scene_yaml::show(spec.settle));
  }
  return spec;
}

// The shape of a frontier or a fluid block: a mesh file or a box, exactly one.
void read_mesh_or_box(const Field& f, const Context& ctx,
                      std::optional<std::filesystem::path>& mesh, std::optional<Box>& box,
                      const std::string& what) {
  if (f["mesh"].exists() == f["box"].exists())
    f.fail(what + " needs exactly one of 'mesh' (a file) or 'box' ({min: [...], max: [...]})");
  if (f["mesh"].exists()) mesh = scene_yaml::read_existing_file(f["mesh"], ctx.folder);
  if (f["box"].exists()) box = scene_yaml::read_box(f["box"], ctx.dimensions);
}

FrontierSpec read_frontier(const Field& f, std::size_t index, const Context& ctx) {
  f.expect_map(
      {"name", "kind", "side", "mesh", "box", "open_top", "position", "orientation", "scale"});
  FrontierSpec spec;
  spec.where = f.where();
  spec.name = f["name"].exists() ? f["name"].text() : "frontier-" + std::to_string(index);
  if (f["kind"].exists())
    spec.kind = f["kind"].word<FrontierKind>(
        {{"semi-analytic", FrontierKind::SemiAnalytic}, {"particles", FrontierKind::Particles}});
  if (f["side"].exists())
    spec.side =
        f["side"].word<FluidSide>({{"inside", FluidSide::Inside}, {"outside", FluidSide::Outside}});
  read_mesh_or_box(f, ctx, spec.mesh, spec.box, "a frontier");
  if (f["open_top"].exists()) {
    if (!spec.box) f["open_top"].fail("open_top applies to a box frontier only; remove it");
    spec.open_top = f["open_top"].boolean();
  }
  if (f["position"].exists()) spec.position = scene_yaml::read_point(f["position"], ctx.dimensions);
  spec.orientation = scene_yaml::read_orientation(f["orientation"], ctx.dimensions);
  spec.scale = f["scale"].positive_or(spec.scale);
  return spec;
}

FluidBlockSpec read_fluid_block(const Field& f, const Context& ctx) {
  f.expect_map({"box", "mesh", "position", "orientation", "scale", "velocity"});
  FluidBlockSpec spec;
  spec.where = f.where();
  read_mesh_or_box(f, ctx, spec.mesh, spec.box, "a fluid block");
  if (f["position"].exists()) spec.position = scene_yaml::read_point(f["position"], ctx.dimensions);
  spec.orientation = scene_yaml::read_orientation(f["orientation"], ctx.dimensions);
  spec.scale = f["scale"].positive_or(spec.scale);
  if (f["velocity"].exists())
    spec.velocity = scene_yaml::read_vector(f["velocity"], ctx.dimensions);
  return spec;
}

ProbeSpec read_probe(const Field& f, const Context& ctx) {
  f.expect_map({"name", "quantity", "at", "direction"});
  ProbeSpec spec;
  spec.where = f.where();
  if (!f["name"].exists()) f.fail("a probe needs a 'name' (it names its rows in probes.csv)");
  spec.name = f["name"].text();
  if (f["quantity"].exists())
    spec.quantity = f["quantity"].word<ProbeQuantity>({{"free-surface", ProbeQuantity::FreeSurface},
                                                       {"pressure", ProbeQuantity::Pressure},
                                                       {"velocity", ProbeQuantity::Velocity},
                                                       {"front", ProbeQuantity::Front}});
  const bool front = spec.quantity == ProbeQuantity::Front;
  const Field at = f["at"], direction = f["direction"];
  if (front && at.exists())
    at.fail("a front probe has no 'at' (it follows the front along 'direction'); remove it");
  if (!front && !at.exists()) f.fail("probe '" + spec.name + "' needs 'at': where it measures");
  if (spec.quantity == ProbeQuantity::FreeSurface)
    spec.at = scene_yaml::read_horizontal(at, ctx.dimensions);
  else if (!front)
    spec.at = scene_yaml::read_point(at, ctx.dimensions);
  if (!front && direction.exists())
    direction.fail("'direction' applies to front probes only; remove it");
  if (direction.exists()) {
    spec.direction = scene_yaml::read_vector(direction, ctx.dimensions);
    if (!(spec.direction.norm() > 1e-12)) direction.fail("the direction must not be zero");
    spec.direction.normalize();  // a front position is measured along a unit vector
  }
  return spec;
}

std::vector<ProbeSpec> read_probes(const Field& f, const Context& ctx) {
  std::vector<ProbeSpec> probes;
  std::map<std::string, int> lines;  // name -> line of its first probe
  for (const Field& item : f.items()) {
    probes.push_back(read_probe(item, ctx));
    const auto [first, fresh] = lines.emplace(probes.back().name, probes.back().where.line);
    if (!fresh)
      item["name"].fail("probe name '" + first->first + "' is used twice (also on line " +
                        std::to_string(first->second) + "); probe names must be unique");
  }
  return probes;
}

OutputSpec read_output(const Field& f) {
  f.expect_map({"every", "probes_every", "bodies_every", "checkpoint_every", "fields"});
  OutputSpec spec;
  spec.every = f["every"].positive_or(spec.every);
  spec.probes_every = f["probes_every"].non_negative_or(spec.probes_every);
  spec.bodies_every = f["bodies_every"].non_negative_or(spec.bodies_every);
  spec.checkpoint_every = f["checkpoint_every"].non_negative_or(spec.checkpoint_every);
  if (f["fields"].exists()) spec.fields = f["fields"].boolean();
  return spec;
}

// An interval far below the run's length asks for more frames or rows than a disk holds, and
// the run would spend its time counting output times (an interval of 1e-300 s never ends).
void check_output_intervals(const Field& f, const OutputSpec& out, const TimeSpec& time) {
  constexpr double kMostOutputs = 1e8;
  const double span = time.end - time.start;
  for (const auto& [key, every] :
       {std::pair{"every", out.every}, std::pair{"probes_every", out.probes_every},
        std::pair{"bodies_every", out.bodies_every},
        std::pair{"checkpoint_every", out.checkpoint_every}})
    if (every > 0.0 && span / every > kMostOutputs)
      f[key].fail("an interval of " + scene_yaml::show(every) + " s" +
                  (f[key].exists() ? "" : " (the default)") + " gives " +
                  scene_yaml::show(span / every) + " outputs over the run's " +
                  scene_yaml::show(span) + " s, more than " + scene_yaml::show(kMostOutputs) +
                  "; give at least " + scene_yaml::show(span / kMostOutputs) + " s");
}

WatchdogSpec read_watchdog(const Field& f) {
  f.expect_map({"min_density_ratio", "max_density_ratio", "min_dt_ratio"});
  WatchdogSpec spec;
  spec.min_density_ratio = f["min_density_ratio"].number_or(spec.min_density_ratio);
  spec.max_density_ratio = f["max_density_ratio"].number_or(spec.max_density_ratio);
  spec.min_dt_ratio = f["min_dt_ratio"].number_or(spec.min_dt_ratio);
  if (!(spec.min_density_ratio > 0.0 && spec.min_density_ratio < 1.0))
    f["min_density_ratio"].fail("min_density_ratio must be in (0, 1), e.g. 0.5");
  if (!(spec.max_density_ratio > 1.0))
    f["max_density_ratio"].fail("max_density_ratio must be above 1, e.g. 1.5");
  if (!(spec.min_dt_ratio > 0.0 && spec.min_dt_ratio < 1.0))
    f["min_dt_ratio"].fail("min_dt_ratio must be in (0, 1), e.g. 0.001");
  return spec;
}

int read_axis(const Field& f) { return f.word<int>({{"x", 0}, {"y", 1}, {"z", 2}}); }

BodyEventSpec read_body_event(const Field& f, const std::vector<FrontierSpec>& frontiers) {
  f.expect_map({"name", "when", "axis", "distance", "value", "frontier"});
  BodyEventSpec e;
  e.where = f.where();
  if (!f["name"].exists()) f.fail("a validation event needs a name, e.g. starts-moving");
  e.name = f["name"].text();
  const std::string event = "validation event '" + e.name + "'";
  if (!f["when"].exists()) f.fail(event + " needs 'when': moves, reaches, crosses or turns-back");
  e.when = f["when"].word<BodyEventKind>({{"moves", BodyEventKind::Moves},
                                          {"reaches", BodyEventKind::Reaches},
                                          {"crosses", BodyEventKind::Crosses},
                                          {"turns-back", BodyEventKind::TurnsBack}});
  if (f["axis"].exists()) e.axis = read_axis(f["axis"]);
  const bool needs_axis = e.when == BodyEventKind::Crosses || e.when == BodyEventKind::TurnsBack;
  if (needs_axis && e.axis < 0) f.fail(event + " needs an axis (x, y or z)");
  if (e.when == BodyEventKind::Crosses) {
    if (!f["value"].exists()) f.fail(event + " needs the 'value' it crosses");
    e.value = f["value"].number();
  } else {
    if (!f["distance"].exists()) f.fail(event + " needs a 'distance' [m]");
    e.distance = f["distance"].positive();
    if (f["value"].exists()) {
      if (e.when != BodyEventKind::TurnsBack)
        f["value"].fail("only crosses and turns-back take a 'value'");
      e.value = f["value"].number();
    }
  }
  if (e.when == BodyEventKind::Reaches) {
    if (!f["frontier"].exists()) f.fail(event + " needs the 'frontier' it reaches");
    e.frontier = f["frontier"].text();
    const bool known = std::any_of(frontiers.begin(), frontiers.end(),
                                   [&](const FrontierSpec& s) { return s.name == e.frontier; });
    if (!known) f["frontier"].fail("no frontier is named '" + e.frontier + "'");
  }
  return e;
}

WedgeTheorySpec read_wedge_theory(const Field& f) {
  f.expect_map({"deadrise", "heel", "half_breadth"});
  WedgeTheorySpec w;
  if (!f["deadrise"].exists()) f.fail("validation.wedge needs its deadrise [deg], e.g. 20");
  if (!f["half_breadth"].exists())
    f.fail("validation.wedge needs its half_breadth [m], keel to chine horizontally");
  w.deadrise_deg = f["deadrise"].positive();
  if (!(w.deadrise_deg < 90.0)) f["deadrise"].fail("deadrise is in degrees and below 90");
  w.heel_deg = f["heel"].number_or(0.0);
  if (!(std::abs(w.heel_deg) < w.deadrise_deg))
    f["heel"].fail("the heel must be smaller than the deadrise, or a face would be level");
  w.half_breadth = f["half_breadth"].positive();
  return w;
}

ValidationSpec read_validation(const Field& f, const Context& ctx,
                               const std::vector<FrontierSpec>& frontiers) {
  f.expect_map({"dx", "reference", "metric", "window", "length_scale", "body", "column",
                "time_scale", "value_scale", "probe", "events", "impact_models", "wedge"});
  ValidationSpec spec;
  if (f["dx"].items().empty())
    f["dx"].fail("validation.dx is required: the list of resolutions to run, e.g. [0.02, 0.01]");
  for (const Field& dx : f["dx"].items()) spec.dx.push_back(dx.positive());
  if (f["reference"].exists())
    spec.reference = scene_yaml::read_existing_file(f["reference"], ctx.folder);
  if (f["metric"].exists()) spec.metric = f["metric"].text();
  if (f["window"].exists()) spec.window = f["window"].numbers();
  spec.length_scale = f["length_scale"].positive_or(spec.length_scale);
  if (f["body"].exists()) spec.body = f["body"].text();
  if (f["column"].exists()) spec.column = f["column"].text();
  spec.time_scale = f["time_scale"].positive_or(spec.time_scale);
  if (f["value_scale"].exists()) spec.value_scale = f["value_scale"].number();
  if (f["probe"].exists()) spec.probe = f["probe"].text();
  for (const Field& e : f["events"].items()) spec.events.push_back(read_body_event(e, frontiers));
  for (const Field& m : f["impact_models"].items())
    spec.impact_models.push_back(m.word<std::string>(
        {{"none", "none"}, {"boundary-force", "boundary-force"}, {"bullet", "bullet"}}));
  if (f["wedge"].exists()) spec.wedge = read_wedge_theory(f["wedge"]);
  return spec;
}

int read_dimensions(const Field& f) {
  if (!f.exists()) f.fail("dimensions is required: 2 (the x-z plane) or 3");
  const int d = f.integer();
  if (d != 2 && d != 3) f.fail("dimensions must be 2 (the x-z plane) or 3, not " + f.text());
  return d;
}

Scene read_scene(const Field& root, const std::filesystem::path& file) {
  root.expect_map({"name", "dimensions", "gravity", "fluid", "resolution", "time", "domain",
                   "frontiers", "fluid_blocks", "bodies", "impact", "probes", "output",
                   "watchdog", "validation"});
  Scene scene;
  scene.file = file;
  scene.name = root["name"].exists() ? root["name"].text() : file.stem().string();
  scene.dimensions = read_dimensions(root["dimensions"]);
  const Context ctx{scene.dimensions, file.parent_path()};
  if (root["gravity"].exists())
    scene.gravity = scene_yaml::read_vector(root["gravity"], ctx.dimensions);
  scene.fluid = read_fluid(root["fluid"]);
  scene.resolution = read_resolution(root["resolution"]);
  scene.time = read_time(root["time"]);
  if (root["domain"].exists()) scene.domain = scene_yaml::read_box(root["domain"], ctx.dimensions);
  const std::vector<Field> frontiers = root["frontiers"].items();
  for (std::size_t i = 0; i < frontiers.size(); ++i)
    scene.frontiers.push_back(read_frontier(frontiers[i], i, ctx));
  for (const Field& block : root["fluid_blocks"].items())
    scene.fluid_blocks.push_back(read_fluid_block(block, ctx));
  scene.bodies = scene_yaml::read_bodies(root["bodies"], ctx.dimensions, ctx.folder);
  // A dry scene (bodies and frontiers only: impact tests) is fine; an empty one is a mistake.
  if (scene.fluid_blocks.empty() && scene.bodies.empty())
    root["fluid_blocks"].fail(
        "a scene needs at least one fluid block or one body, e.g. fluid_blocks: "
        "[{box: {min: [0, 0, 0], max: [1, 1, 1]}}]");
  if (scene.time.settle > 0.0 && scene.fluid_blocks.empty())
    root["time"]["settle"].fail("a dry scene has no fluid to settle; remove time.settle");
  scene.impact = scene_yaml::read_impact(root["impact"]);
  scene.probes = read_probes(root["probes"], ctx);
  scene.output = read_output(root["output"]);
  check_output_intervals(root["output"], scene.output, scene.time);
  scene.watchdog = read_watchdog(root["watchdog"]);
  if (root["validation"].exists())
    scene.validation = read_validation(root["validation"], ctx, scene.frontiers);
  return scene;
}

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::filesystem::path& file,
                  const std::vector<Override>& overrides) {
  scene_yaml::Source source{file.string(), {}};
  const YAML::Node root = scene_yaml::load_scene_document(yaml_text, source.file);
  source.overridden = scene_yaml::apply_overrides(root, overrides);
  try {
    return read_scene(Field::root(source, root),
                      std::filesystem::absolute(file).lexically_normal());
  } catch (const YAML::Exception& e) {
    // The reader checks types before converting, so this is a gap in it; still name the line.
    throw InputError(SourceLocation{source.file, e.mark.line + 1, e.mark.column + 1, ""},
                     "unexpected YAML value: " + e.msg);
  }
}

Scene load_scene(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  const SourceLocation where{file.string(), 0, 0, ""};
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(where, "scene file not found; check the path (a relative one starts from " +
                                std::filesystem::current_path(ec).string() + ")");
  if (std::filesystem::is_directory(file, ec))
    throw InputError(where, "this is a folder; give the scene file in it, e.g. " +
                                (file / "scene.yaml").string());
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where, "the scene file cannot be read; check its permissions");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_scene(text, file, overrides);
}

}  // namespace flotsam
