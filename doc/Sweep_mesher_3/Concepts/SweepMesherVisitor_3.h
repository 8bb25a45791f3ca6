/*!
\ingroup PkgSweepMesher3Concepts
\cgalConcept

The concept `SweepMesherVisitor_3` describes the visitor of `CGAL::make_sweep_mesh_3()`
(named parameter `visitor`): it is told when each stage of the sweep is done, with a one-line
summary for a user, and it may stop the work between two stages. The stages, in order:
`"validate"` (only when the input is validated), `"find sweep"`, `"parameterize"`,
`"discretize"`, `"mesh source cap"`, `"project and sweep"` and, when the hexahedra were
optimized, `"optimize"`.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Sweep_3::Default_sweep_visitor`}
\cgalHasModelsEnd
*/
class SweepMesherVisitor_3
{
public:
  /*!
  called after the stage `stage`, with what it found or did (the line the command line
  program prints).
  */
  void after_stage(const std::string& stage, const std::string& summary);

  /*!
  asked after each stage; `true` stops the work with a `CGAL::Sweep_3::Sweep_error` whose
  code is `CGAL::Sweep_3::Error_code::CANCELLED` (nothing is returned).
  */
  bool stop_requested() const;

  /*!
  optional: called during the long stage `stage` with the fraction of it done, from 0 to 1, in
  the thread that called the mesher (for `"project and sweep"`: about 50 times, as the inner
  layers are computed). A visitor without this member is simply not told.
  */
  void progress(const std::string& stage, double fraction);
};
