// silclip — OpenMesh's headers, the one place that includes them (mesh/tri_mesh.h, the
// progressive hull's mesh; mesh/builtin_models.cpp, the Catmull-Clark subdivision).
//
// OpenMesh's VectorT default constructor leaves its coordinates unset, and the vertex property
// that holds them default-constructs one per new vertex before assigning it; GCC's
// -Wmaybe-uninitialized flags that inside the standard headers when a point is copied in. The
// suppression covers OpenMesh's headers and the standard headers they read first, not the
// code that includes them: include this header before any other.
#pragma once
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
