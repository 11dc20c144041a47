#pragma once
/// @file Corrections to a binary FBX as Debian 12's Assimp (5.2.5) writes it, so that
/// FBX readers take it as tcap means it:
///  - the null record that closes every node's list of children (and the top-level list)
///    is missing: Assimp 5.2 writes it as an empty string (assimp/assimp#4686, fixed by
///    #4824 after 5.2.5), and Blender's importer refuses the file ("failed to read nested
///    block sentinel"). The node tree is re-serialised with the records and the end offsets
///    they move; a file that has them keeps them.
///  - GlobalSettings: Assimp writes UnitScaleFactor 1 (centimetres), TimeMode 24 fps and a
///    one-second time span whatever the scene; tcap's scene is in metres at the run's frame
///    rate, so UnitScaleFactor (and OriginalUnitScaleFactor) become 100, TimeMode custom
///    (14) with CustomFrameRate the frame rate, and TimeSpanStop the animation's end.
/// Binary layout (FBX 7.x, as Blender's reader documents it): a 27-byte header with the
/// version; nodes of end offset, property count and property bytes (64-bit from version
/// 7500, 32-bit before), a name, the properties, the children, a null record of 25 (13)
/// zero bytes where there are children; a top-level null record; the footer.

#include <string>

namespace tcap::exporter {

/// What FixAssimpFbx writes into GlobalSettings.
struct FbxSceneSettings {
  double fps = 30.0;         ///< the animation's frame rate (> 0)
  double duration_s = 0.0;   ///< its last key's time (s, >= 0)

  /// @throws std::invalid_argument naming the field unless fps > 0 and duration_s >= 0.
  void Validate() const;
};

/// The corrected bytes of `fbx`.
/// @throws std::invalid_argument for invalid settings, or when `fbx` is not a binary FBX or
/// a node's offsets run past the file (the message says where).
std::string FixAssimpFbx(const std::string& fbx, const FbxSceneSettings& settings);

}  // namespace tcap::exporter
