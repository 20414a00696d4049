// SPDX-License-Identifier: GPL-3.0-or-later
// An OpenCASCADE face as a ParametricSurface_3: the point and first derivatives of the face's
// surface at (u,v) of the face's own parameters (BRepAdaptor_Surface::D1), optionally with u
// mirrored (u' = -u) so that a cap's loops turn the same way as its partner's in (u,v).
#ifndef SWEEP_MESHER_3_CAD_OCC_FACE_SURFACE_3_H
#define SWEEP_MESHER_3_CAD_OCC_FACE_SURFACE_3_H

#include <Sweep_mesher_3/CAD/internal/before_opencascade.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <BRepAdaptor_Surface.hxx>
#include <BRepTools.hxx>
#include <GeomAbs_SurfaceType.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <memory>
#include <string>

namespace Sweep_mesher_3 {

// The name of an OpenCASCADE surface type, for reports and messages.
inline std::string surface_type_name(GeomAbs_SurfaceType type) {
  switch (type) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "Bezier surface";
    case GeomAbs_BSplineSurface: return "B-spline surface";
    case GeomAbs_SurfaceOfRevolution: return "surface of revolution";
    case GeomAbs_SurfaceOfExtrusion: return "surface of extrusion";
    case GeomAbs_OffsetSurface: return "offset surface";
    default: return "other surface";
  }
}

// The face's orientation is ignored: du x dv is the normal of the surface, which points into
// the solid for a face that is reversed in it. Copies share one adaptor, which OpenCASCADE
// does not make safe to evaluate from several threads at once.
template <class Kernel>
class Occ_face_surface_3 {
public:
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;

  explicit Occ_face_surface_3(const TopoDS_Face& face, bool mirror_u = false)
    : face_(face), surface_(std::make_shared<const BRepAdaptor_Surface>(face, true)), mirror_(mirror_u)
  {
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    if (!(u0 < u1) || !(v0 < v1))
      throw Sweep_error(Error_code::invalid_surface, "Occ_face_surface_3: the face has an empty (u,v) range");
    domain_ = mirror_ ? Parameter_domain<FT>{FT(-u1), FT(-u0), FT(v0), FT(v1)}
                      : Parameter_domain<FT>{FT(u0), FT(u1), FT(v0), FT(v1)};
  }

  Point_3 operator()(const FT& u, const FT& v) const {
    return point(surface_->Value(face_u(u), CGAL::to_double(v)));
  }
  Vector_3 du(const FT& u, const FT& v) const {
    gp_Pnt p;
    gp_Vec su, sv;
    surface_->D1(face_u(u), CGAL::to_double(v), p, su, sv);
    return mirror_ ? -vector(su) : vector(su);
  }
  Vector_3 dv(const FT& u, const FT& v) const {
    gp_Pnt p;
    gp_Vec su, sv;
    surface_->D1(face_u(u), CGAL::to_double(v), p, su, sv);
    return vector(sv);
  }
  // The bounding rectangle of the face's (u,v) (BRepTools::UVBounds), mirrored with u.
  const Parameter_domain<FT>& domain() const { return domain_; }

  const TopoDS_Face& face() const { return face_; }
  bool mirrored() const { return mirror_; }
  GeomAbs_SurfaceType type() const { return surface_->GetType(); }

private:
  double face_u(const FT& u) const { return mirror_ ? -CGAL::to_double(u) : CGAL::to_double(u); }
  static Point_3 point(const gp_Pnt& p) { return Point_3(FT(p.X()), FT(p.Y()), FT(p.Z())); }
  static Vector_3 vector(const gp_Vec& d) { return Vector_3(FT(d.X()), FT(d.Y()), FT(d.Z())); }

  TopoDS_Face face_;
  std::shared_ptr<const BRepAdaptor_Surface> surface_;
  bool mirror_;
  Parameter_domain<FT> domain_;
};

} // namespace Sweep_mesher_3

#endif
