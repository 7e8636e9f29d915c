#include "flatslide/recorder.h"

namespace flatslide {

StateRecord state_from_env(const SlideEnv& env) { return make_state(env.scene(), env.states()); }

}  // namespace flatslide
