//===- GltfReading.h - Reading back what the glTF writer wrote (tests) ----===//
#ifndef OCE_TEST_GLTFREADING_H
#define OCE_TEST_GLTFREADING_H

#include <tiny_gltf.h>

#include <cstring>
#include <vector>

namespace oce::testing {

/// The floats of accessor \p A (tightly packed, as the writer makes them).
inline std::vector<float> gltfFloats(const tinygltf::Model &M, int A) {
  const tinygltf::Accessor &Acc = M.accessors.at(A);
  const tinygltf::BufferView &V = M.bufferViews.at(Acc.bufferView);
  const unsigned char *P =
      M.buffers.at(V.buffer).data.data() + V.byteOffset + Acc.byteOffset;
  std::vector<float> Out(Acc.count *
                         tinygltf::GetNumComponentsInType(Acc.type));
  std::memcpy(Out.data(), P, Out.size() * sizeof(float));
  return Out;
}

} // namespace oce::testing

#endif // OCE_TEST_GLTFREADING_H
