//===- RenderList.cpp - Render lists and push/pop hierarchies -------------===//
#include "oce/render/RenderList.h"

#include "oce/render/Canvas.h"
#include "oce/structuring/Frame.h"

#include <algorithm>

namespace oce {

RenderList &RenderList::add(OCE_Object &O) {
  Items.push_back(&O);
  return *this;
}

bool RenderList::remove(const OCE_Object &O) {
  auto End = std::remove(Items.begin(), Items.end(), &O);
  bool Found = End != Items.end();
  Items.erase(End, Items.end());
  return Found;
}

bool RenderList::contains(const OCE_Object &O) const {
  return std::find(Items.begin(), Items.end(), &O) != Items.end();
}

void RenderList::render(double T) {
  // A copy: an object's render may change the list (the lists are dynamic).
  std::vector<OCE_Object *> Now = Items;
  for (OCE_Object *O : Now)
    O->render(T);
}

RenderHierarchy::RenderHierarchy(const Eigen::Isometry3d &Local,
                                 std::string Name)
    : RenderList(std::move(Name)) {
  setTransform(Local);
}

RenderHierarchy::RenderHierarchy(TransformFunction Local, std::string Name)
    : RenderList(std::move(Name)), Transform(std::move(Local)) {}

RenderHierarchy::RenderHierarchy(const Frame &F, std::string Name)
    : RenderList(std::move(Name)) {
  const Frame *Of = &F;
  Transform = [Of](double T) {
    FrameMotion M = Of->worldMotion(T);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = M.Orientation.matrix();
    X.translation() = M.Origin.eigen();
    return X;
  };
}

void RenderHierarchy::setTransform(const Eigen::Isometry3d &Local) {
  Transform = [Local](double) { return Local; };
}

void RenderHierarchy::render(double T) {
  TransformScope Scope(Transform(T));
  RenderList::render(T);
}

} // namespace oce
