/**
 * @class   vtkHexExistenceCheck
 * @brief   Does a boundary quad mesh admit a hex mesh of the solid it bounds? (Erickson 2014)
 *
 * Input: a vtkPolyData of quads forming one or more closed, oriented, embedded surfaces bounding a compact domain
 * Ω ⊂ R³, with normals pointing out of Ω (outer boundaries outward, voids towards the void's inside). Theorem
 * (Erickson 2014): Q is the boundary of a topological hex mesh of Ω iff every connected component of Ω is bounded
 * by an even number of quads and every subgraph of Q that is null-homologous in Ω has an even number of edges.
 * Parity is checked on a basis of the loops that bound in Ω (Σ genus of the boundary components of them).
 *
 * Output 0: the input (shallow copy) with field data `AdmitsHexMesh` (0/1), `QuadCount`, `Reason` ("odd number of
 * quads", "odd cycle bounding in the domain" or "admits"), `EvenQuadCount`, `Bipartite`, `Colorable`,
 * `BoundaryComponents`, `DomainComponents`, `Genus` (one value per boundary component), `TotalGenus`,
 * `HandleLoopCount`, `WitnessLoop` (index of the witness in output 1's `HandleLoop`, or −1), `Method`, and, for the
 * linking method, `LinkingMatrix` (2g tuples of 2g components); point data `Valence`, `VertexColor` (a BFS
 * 2-coloring, proper iff Bipartite), `BoundaryComponent`, `OnWitness`; cell data `BoundaryComponent`,
 * `DomainComponent`.
 * Output 1: the handle basis as closed polylines over the input's points (first point repeated at the end), one
 * cell per closed walk, with cell data `HandleLoop` (index of the handle cycle; a cycle on several boundary
 * components has one walk on each), `EdgeCount` (edges of the whole cycle), `Odd` and `Witness` (0/1).
 *
 * Method: Linking (default: linking numbers of pushed-off homology generators, no volume mesh), Homology (Z2
 * homology of a TetGen tetrahedralization) or Both (a disagreement is an error).
 *
 * Errors (RequestData returns 0, empty outputs): non-quad faces, open, non-manifold or non-orientable input,
 * coincident vertices, self-intersections (when DetectSelfIntersections is on or the homology method runs; the
 * homology method also asks TetGen), an orientation that does not describe a solid.
 */
#ifndef vtkHexExistenceCheck_h
#define vtkHexExistenceCheck_h

#include "cmFiltersTopologyModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <string>

namespace cm
{
struct HexCheckResult;
}

class CMFILTERSTOPOLOGY_EXPORT vtkHexExistenceCheck : public vtkPolyDataAlgorithm
{
public:
  static vtkHexExistenceCheck* New();
  vtkTypeMacro(vtkHexExistenceCheck, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    Linking = 0,
    Homology = 1,
    Both = 2
  };

  ///@{
  /// Which algorithm finds the loops bounding in Ω: Linking (default), Homology or Both.
  vtkSetClampMacro(Method, int, Linking, Both);
  vtkGetMacro(Method, int);
  void SetMethodToLinking() { this->SetMethod(Linking); }
  void SetMethodToHomology() { this->SetMethod(Homology); }
  void SetMethodToBoth() { this->SetMethod(Both); }
  const char* GetMethodAsString();
  ///@}

  ///@{
  /// Detect self-intersections (a fast grid-based triangle-pair test) also for the linking method (default on; the
  /// homology method always runs it).
  vtkSetMacro(DetectSelfIntersections, vtkTypeBool);
  vtkGetMacro(DetectSelfIntersections, vtkTypeBool);
  vtkBooleanMacro(DetectSelfIntersections, vtkTypeBool);
  ///@}

  ///@{
  /// The homology method also runs TetGen's own self-intersection detection before tetrahedralizing (default on;
  /// TetGen cannot recover from input it finds self-intersecting, but its detection is slow on large coplanar
  /// patches).
  vtkSetMacro(TetGenSelfIntersectionCheck, vtkTypeBool);
  vtkGetMacro(TetGenSelfIntersectionCheck, vtkTypeBool);
  vtkBooleanMacro(TetGenSelfIntersectionCheck, vtkTypeBool);
  ///@}

  ///@{
  /// TetGen switches for the homology method's tetrahedralization (default "pYQ"; must preserve the boundary).
  vtkSetStringMacro(TetGenSwitches);
  vtkGetStringMacro(TetGenSwitches);
  ///@}

  ///@{
  /// Push-off distance of the linking method as a fraction of the shortest edge at each vertex (default 0.05).
  vtkSetClampMacro(PushOffFraction, double, 1e-6, 0.25);
  vtkGetMacro(PushOffFraction, double);
  ///@}

  ///@{
  /// Replace the witness by the shortest odd bounding walk through its vertices (default on).
  vtkSetMacro(ShortenWitness, vtkTypeBool);
  vtkGetMacro(ShortenWitness, vtkTypeBool);
  vtkBooleanMacro(ShortenWitness, vtkTypeBool);
  ///@}

  ///@{
  /// Results of the last successful update: AdmitsHexMesh is 1/0, or −1 before a successful update.
  vtkGetMacro(AdmitsHexMesh, int);
  const char* GetReason() { return this->Reason.c_str(); }
  ///@}

  /// After a failed update: 1 when the input was at fault (invalid surface, self-intersections, orientation),
  /// 0 for an internal error. −1 after a successful update.
  vtkGetMacro(InputWasInvalid, int);

#if !defined(__VTK_WRAP__)
  /// Everything the last successful update computed (C++ only), or nullptr.
  const cm::HexCheckResult* GetResult() const { return this->Result.get(); }
#endif

protected:
  vtkHexExistenceCheck();
  ~vtkHexExistenceCheck() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = Linking;
  vtkTypeBool DetectSelfIntersections = 1;
  vtkTypeBool TetGenSelfIntersectionCheck = 1;
  char* TetGenSwitches = nullptr;
  double PushOffFraction = 0.05;
  vtkTypeBool ShortenWitness = 1;
  int AdmitsHexMesh = -1;
  int InputWasInvalid = -1;
  std::string Reason;
  std::unique_ptr<cm::HexCheckResult> Result;

private:
  vtkHexExistenceCheck(const vtkHexExistenceCheck&) = delete;
  void operator=(const vtkHexExistenceCheck&) = delete;
};

#endif
