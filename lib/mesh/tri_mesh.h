// silclip — TriMesh: the OpenMesh mesh used where topology changes (edge collapses of the
// progressive hull). Double-precision points: hull placement must stay exact-ish far from the
// origin. Built only from a validated RawMesh (load_mesh), never by OpenMesh's own readers.
#pragma once
#include "mesh/openmesh_headers.h"

#include "mesh/raw_mesh.h"

namespace silclip {

struct TriMeshTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>;

// Every face is added; a face OpenMesh refuses (which validation should have made impossible)
// is an InputError, not a silent drop.
TriMesh to_trimesh(const RawMesh& mesh);

// Positions and faces of the live (not deleted) elements, renumbered densely.
RawMesh from_trimesh(const TriMesh& mesh);

}  // namespace silclip
