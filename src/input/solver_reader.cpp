// The solver section of the scene file (solver_reader.hpp; docs/SCENE.md, "solver").
#include "solver_reader.hpp"

namespace torslip::input {

void read_solver(const Reader& r, const Node& n, SolverConfig& solver) {
  const Map m(r, n, "solver",
              {"method", "operator", "tolerance", "max_iterations", "max_bisections", "rings", "nested_start",
               "preconditioner", "coupling", "loading_steps"});
  solver.mark = r.mark(n);
  if (m.has("coupling")) {
    solver.coupling = static_cast<Coupling>(
        r.word(*m.get("coupling"), m.path("coupling"), "coupling", {"auto", "none", "goodman", "full"}));
    solver.coupling_mark = r.mark(*m.get("coupling"));
  }
  if (m.has("loading_steps")) solver.loading_steps = m.integer("loading_steps", 1, 10000);
  if (m.has("method")) {
    solver.method =
        static_cast<Method>(r.word(*m.get("method"), m.path("method"), "method",
                                   std::vector<std::string>(method_words.begin(), method_words.end())));
    solver.method_mark = r.mark(*m.get("method"));
  }
  if (m.has("operator")) {
    solver.operator_kind = static_cast<OperatorKind>(
        r.word(*m.get("operator"), m.path("operator"), "operator", {"auto", "dense", "fft"}));
    solver.operator_mark = r.mark(*m.get("operator"));
  }
  if (m.has("preconditioner"))
    solver.lattice_preconditioner = r.word(*m.get("preconditioner"), m.path("preconditioner"),
                                           "preconditioner", {"auto", "diagonal"}) == 0;
  if (m.has("nested_start"))
    solver.nested_start =
        r.word(*m.get("nested_start"), m.path("nested_start"), "nested_start", {"auto", "off"}) == 0;
  if (m.has("rings")) {
    solver.rings = m.integer("rings", 2, max_rings);
    solver.rings_mark = r.mark(*m.get("rings"));
  }
  if (m.has("tolerance")) {
    const Node t = *m.get("tolerance");
    solver.tolerance = r.number(t, m.path("tolerance"));
    if (!(solver.tolerance > 0.0 && solver.tolerance < 1.0)) {
      r.fail(t, m.path("tolerance"), "must satisfy 0 < tolerance < 1, got " + t.Scalar());
    }
  }
  if (m.has("max_iterations")) solver.max_iterations = m.integer("max_iterations", 1);
  if (m.has("max_bisections")) solver.max_bisections = m.integer("max_bisections", 0, 30);
}

}  // namespace torslip::input
