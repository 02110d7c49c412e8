#include <phigs/animation/transform_fields.hpp>

namespace phigs::animation {

Matrix4 transformMatrix(const TransformFields& f) noexcept {
  const Matrix4 sr = rotationMatrix(f.scaleOrientation);
  return translate3(f.translation) * translate3(f.centre) * rotationMatrix(f.rotation) * sr * scale3(f.scale) *
         rotationMatrix(glm::conjugate(f.scaleOrientation)) * translate3(-f.centre);
}

}  // namespace phigs::animation
