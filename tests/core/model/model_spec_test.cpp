#include <doctest/doctest.h>

#include "core/base/input_error.h"
#include "core/model/model_spec.h"
#include "core/model/qlk.h"

using namespace gdch;

TEST_CASE("a model spec names a model and, after colons, its options") {
  const ModelRegistry registry = BuiltinModels();
  const ModelSpec plain = ParseModelSpec("qlk", registry, "--models");
  CHECK(plain.model == "qlk");
  CHECK(plain.label == "qlk");
  CHECK(plain.options.empty());
  const ModelSpec sharp = ParseModelSpec("qlk:lambda=0.5", registry, "--models");
  CHECK(sharp.model == "qlk");
  CHECK(sharp.label == "qlk:lambda=0.5");
  CHECK(sharp.options.As<QlkOptions>().lambda == 0.5);
}

TEST_CASE("a bad model spec says what is wrong and where") {
  const ModelRegistry registry = BuiltinModels();
  CHECK_THROWS_WITH_AS(ParseModelSpec("qlq", registry, "--models"), doctest::Contains("--models: unknown model \"qlq\""), InputError);
  CHECK_THROWS_WITH_AS(ParseModelSpec("qlk:lambda", registry, "--models"),
                       "--models: \"lambda\" in \"qlk:lambda\": expected OPTION=VALUE", InputError);
  CHECK_THROWS_WITH_AS(ParseModelSpec("qlk:depth=2", registry, "--models"),
                       "--models: qlk/depth: model qlk takes no option \"depth\" (its options: lambda)", InputError);
  CHECK_THROWS_WITH_AS(ParseModelSpec("qlk:lambda=-3", registry, "--models"),
                       doctest::Contains("--models: qlk/lambda: expected a number"), InputError);
}
