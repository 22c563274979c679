#include "freefloat/io/excitation_reader.hpp"

#include <numbers>

namespace freefloat {

Excitation readExcitation(const ConfigReader& r) {
  r.expectKeys({"constant", "sine", "step"});
  if (r.keys().size() != 1)
    throw r.error("has " + std::to_string(r.keys().size()) + " kinds", "exactly one of constant, sine, step");
  Excitation e;
  if (auto c = r.optional("constant")) {
    e.value = c->number();
  } else if (auto s = r.optional("sine")) {
    s->expectKeys({"amplitude", "frequency", "omega", "phase", "offset", "start"});
    e.kind = Excitation::Kind::Sine;
    e.amplitude = s->at("amplitude").number();
    const auto f = s->optional("frequency"), w = s->optional("omega");
    if (f.has_value() == w.has_value())
      throw s->error("needs its rate once", "one of frequency (Hz), omega (rad/s)");
    e.frequency = f ? f->nonNegative("Hz") : w->nonNegative("rad/s") / (2.0 * std::numbers::pi);
    if (auto p = s->optional("phase")) e.phase = p->number();
    if (auto o = s->optional("offset")) e.offset = o->number();
    if (auto t0 = s->optional("start")) e.start = t0->nonNegative("s");
  } else {
    const ConfigReader st = r.at("step");
    st.expectKeys({"time", "value", "initial"});
    e.kind = Excitation::Kind::Step;
    e.time = st.at("time").nonNegative("s");
    e.value = st.at("value").number();
    if (auto i = st.optional("initial")) e.initial = i->number();
  }
  return e;
}

}  // namespace freefloat
