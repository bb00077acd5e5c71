"""``panto-mj generate``: write the MuJoCo twin (MJCF) of a lattice and stiffness set."""
from __future__ import annotations

from pathlib import Path

from ._common import UserError
from ..model.lattice import Lattice
from ._common import add_bending_arg, add_lattice_args, add_stiffness_args, add_test_args, test_from_args
from ._dynamic_twin import add_mass_args, dynamic_from_args

# panto_mj.twin imports MuJoCo: load it only when the command runs, so that the
# other commands (and `panto-mj --help`) work even where MuJoCo cannot start
LAYOUTS = ("star", "fiber", "forest", "layers")

NAME = "generate"
HELP = "write the MuJoCo model (MJCF) of a lattice: capsule links, hinge/slide springs, grips"
ORDER = 20
EPILOG = ("Units in the model: mm, N, s (mass in tonnes), energy N·mm, angles rad. The file holds "
          "its own metadata (lattice, stiffness laws) so that `panto-mj check` and "
          "`panto-mj simulate` can read it back; edit stiffness attributes by hand if you like.")


def add_arguments(p):
    p.epilog = EPILOG
    add_lattice_args(p)
    add_stiffness_args(p, required=True)
    add_test_args(p)
    p.add_argument("--u-max", type=float, default=12.0, help="grip travel at λ = 1, mm (default 12)")
    add_bending_arg(p, help="bending law: b(1+cos β) of Eq. 1 (default; carried to x⁴ by MuJoCo's "
                            "polynomial stiffness) or ½bδ² (exact)")
    p.add_argument("--layout", choices=LAYOUTS, default="star",
                   help="kinematic trees: star (one per main node, default: fastest), fiber (one per "
                        "fiber), forest (one per segment), layers (star, one tree per fiber layer at "
                        "each pivot: pivots can break at run time)")
    p.add_argument("--beam", type=float, default=1.0, help="beam side drawn as capsule diameter, mm (default 1)")
    p.add_argument("--layer-gap", type=float, default=2.0,
                   help="distance between the planes of the two fiber families, mm (default 2)")
    p.add_argument("--dynamics", choices=["fixed", "spectrum"], default="fixed",
                   help="per-dof armature and damping: fixed (tau = 3e-5 s, zeta = 1, default) or chosen "
                        "from the spectrum of the twin's constrained stiffness (slowest mode critically "
                        "damped, down by --rho per step); `simulate --twin-dynamics` then uses them")
    p.add_argument("--rho", type=float, default=0.3,
                   help="with --dynamics spectrum: contraction per step of the slowest mode (default 0.3)")
    p.add_argument("--scene", action="store_true",
                   help="also write scene.xml (light, camera, includes the model) next to the model")
    p.add_argument("-o", "--out", required=True, help="MJCF file to write, e.g. model.xml")
    add_mass_args(p)


def run(args) -> int:
    from ..twin.files import write_model, write_scene
    from ..twin.options import check_size, Dynamics, VisualOptions
    from ..twin.spec import generate
    out = Path(args.out)
    if out.suffix.lower() != ".xml":
        raise UserError(f"-o {args.out}: the MJCF file name must end in .xml")
    if not out.parent.exists():
        raise UserError(f"-o {args.out}: directory {out.parent} does not exist; create it first")
    if isinstance(args.nx, int) and isinstance(args.ny, int) and isinstance(args.subdivisions, int) \
            and args.nx > 0 and args.ny > 0 and args.subdivisions > 0:
        check_size(args.nx, args.ny, args.subdivisions)      # before building a huge lattice
    lat = Lattice(args.nx, args.ny, args.pitch, args.subdivisions, args.fiber_angle)
    test = test_from_args(args)
    u_max = -abs(args.u_max) if test.kind == "compression" else args.u_max
    for k in ("a", "b", "s"):
        v = getattr(args, k)
        if not v > 0:
            raise UserError(f"--{k} {v}: stiffness must be > 0 ({'N/mm' if k == 'a' else 'N·mm'})")
    if not 0 < args.rho < 1:
        raise UserError(f"--rho {args.rho}: the contraction per step must be between 0 and 1")
    visual = VisualOptions(beam_mm=args.beam, layer_gap_mm=args.layer_gap)
    dyn = dynamic_from_args(args)
    if dyn is None:
        spec = generate(lat, args.a, args.b, args.s, u_max=u_max, bending=args.bending, layout=args.layout,
                        test=test, visual=visual, dynamics=Dynamics(rule=args.dynamics, rho=args.rho))
    else:                      # a twin with mass and damping (issue 20)
        from ..model.assembly import Stiffness, build_model
        from ..twin.inertia import dynamic_spec
        model = build_model(lat, Stiffness(args.a, args.b, args.s), u_max=u_max, bending=args.bending, test=test)
        spec = dynamic_spec(model, *dyn, axial=args.axial_mass, layout=args.layout, visual=visual,
                            integrator=args.integrator)
    write_model(spec, out)
    what = "" if test.kind == "bias_extension" else f"; test {test.label()}"
    print(f"{test.lattice(lat).describe()}{what}\na = {args.a:g} N/mm, b = {args.b:g} N·mm, s = {args.s:g} N·mm "
          f"({args.bending} bending), layout {args.layout}")
    if dyn is not None:
        print(f"dynamic: μ = {dyn[0].line_density_g_per_mm:g} g/mm, m_p = {dyn[0].pivot_mass_g:g} g, "
              f"α = {dyn[1].alpha:g} 1/s, β = {dyn[1].beta:g} s ({args.axial_mass} mass, {args.integrator})")
    print(f"wrote {out}")
    if args.scene:
        sc = write_scene(out, out.with_name("scene.xml"), lat)
        print(f"wrote {sc}")
    return 0
