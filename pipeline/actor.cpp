#include "pipeline/actor.h"

#include "pipeline/human.h"

namespace eugene::pipeline {

core::Result<std::unique_ptr<Actor>> make_actor(const scenes::Actor& actor, double fps,
                                                LibraryCache& libraries,
                                                const locomotion::MotionLibrarySettings& settings) {
  switch (actor.kind) {
    case scenes::ActorKind::kHuman: {
      const std::string folder = actor.motion_library.string();
      std::shared_ptr<const locomotion::MotionLibrary> library;
      for (const auto& [path, loaded] : libraries)
        if (path == folder) library = loaded;
      if (!library) {
        auto built = locomotion::MotionLibrary::load(actor.motion_library, settings);
        if (!built) return std::unexpected(built.error());
        library = std::make_shared<const locomotion::MotionLibrary>(std::move(*built));
        libraries.emplace_back(folder, library);
      }
      auto human = HumanActor::make(std::move(library), fps, actor.gait_phase);
      if (!human) return std::unexpected(human.error());
      return std::unique_ptr<Actor>(std::move(*human));
    }
  }
  return core::fail(core::ErrorCode::kInternal, "actor kind without an implementation");
}

}  // namespace eugene::pipeline
