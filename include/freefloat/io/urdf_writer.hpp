#pragma once
// URDF export of a Model, with freefloat's joint extensions, such that loadUrdf reads it back
// into the same dynamics (docs/urdf.md, "Export").
#include <stdexcept>
#include <string>

#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/model.hpp"

namespace freefloat {

struct UrdfWriteOptions {
  /// Name of the root link of a fixed-base model when the model has none of its own (a model
  /// built in code; a loaded one keeps its URDF root link as a frame on the world).
  std::string root_link = "world";
};

/// A model that URDF (as loadUrdf reads it) cannot express: a planar or free-flyer joint below
/// the root, a moving body without mass, duplicate names, a non-finite number, ...
class UrdfWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The UrdfOptions::root under which loadUrdf reads the export back as this model: Planar or
/// FreeFlyer when body 1 hangs on the world by such a joint (the loader's "root"), else Fixed.
/// That root joint is not written into the URDF: the caller chooses it again when loading.
RootJoint urdfRootJoint(const Model& model);

/// The model as URDF text. Throws UrdfWriteError for what URDF cannot express.
std::string toUrdf(const Model& model, const UrdfWriteOptions& options = {});

/// toUrdf written to `path`; returns the root joint to load it with (urdfRootJoint).
/// Throws UrdfWriteError, also when the file cannot be written.
RootJoint writeUrdf(const Model& model, const std::string& path, const UrdfWriteOptions& options = {});

}  // namespace freefloat
