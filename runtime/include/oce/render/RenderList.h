//===- oce/render/RenderList.h - Render lists and hierarchies ---*- C++ -*-===//
//
// Thesis §7.2.6: "A render-list is a list of renderable objects ... A
// render-hierarchy is hierarchy in the fashion of the common graphics
// push-pop hierarchy. The lists and hierarchy are dynamic ones and they can
// be modified as needed during simulation." Both are objects themselves, so
// lists hold hierarchies and hierarchies hold lists.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_RENDERLIST_H
#define OCE_RENDER_RENDERLIST_H

#include "oce/core/Object.h"

#include <Eigen/Geometry>

#include <functional>
#include <vector>

namespace oce {

class Frame;

/// Objects drawn in order. The list does not own them: they are the
/// simulation's objects, drawn as they are at the frame's time.
class RenderList : public OCE_Object {
public:
  RenderList() = default;
  explicit RenderList(std::string Name) : OCE_Object(std::move(Name)) {}

  RenderList &add(OCE_Object &O);
  /// Removes \p O (every occurrence); true if it was there.
  bool remove(const OCE_Object &O);
  void clear() { Items.clear(); }
  std::size_t size() const { return Items.size(); }
  bool contains(const OCE_Object &O) const;

  void render(double T) override;

  std::string typeName() const override { return "RenderList"; }
  void save(StateArchive &) const override {} // what it holds saves itself
  void restore(StateArchive &) override {}

private:
  std::vector<OCE_Object *> Items;
};

/// A render list drawn inside a transform: push, draw the children, pop.
/// The transform is fixed, a function of time, or a Frame's motion (so a
/// hierarchy follows a moving frame of the partitioning layer).
class RenderHierarchy : public RenderList {
public:
  using TransformFunction = std::function<Eigen::Isometry3d(double T)>;

  explicit RenderHierarchy(
      const Eigen::Isometry3d &Local = Eigen::Isometry3d::Identity(),
      std::string Name = "");
  explicit RenderHierarchy(TransformFunction Local, std::string Name = "");
  /// Children drawn in \p F's axes (F's motion in the world at each time).
  explicit RenderHierarchy(const Frame &F, std::string Name = "");

  void setTransform(const Eigen::Isometry3d &Local);
  void setTransform(TransformFunction Local) { Transform = std::move(Local); }
  Eigen::Isometry3d transformAt(double T) const { return Transform(T); }

  void render(double T) override;
  std::string typeName() const override { return "RenderHierarchy"; }

private:
  TransformFunction Transform;
};

} // namespace oce

#endif // OCE_RENDER_RENDERLIST_H
