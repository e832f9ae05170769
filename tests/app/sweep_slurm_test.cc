#include "app/sweep_slurm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace footfall {
namespace {

using ::testing::HasSubstr;

TEST(SweepSlurmTest, ScriptIsAnArrayOverTheBatches) {
  SlurmOptions options;
  options.partition = "short";
  options.time = "00:30:00";
  options.cpus_per_task = 2;
  options.max_parallel = 4;
  const std::string script =
      SlurmScript(SweepDir("/scratch/it's here"), {{"r0001", "r0002"}, {"r0005"}}, options,
                  "/opt/footfall/bin/footfall");
  EXPECT_THAT(script, ::testing::StartsWith("#!/bin/bash\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-1%4\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --partition=short\n#SBATCH --time=00:30:00\n"));
  EXPECT_THAT(script, ::testing::Not(HasSubstr("--account")));
  EXPECT_THAT(script, HasSubstr("batches=(\n  'r0001 r0002'\n  'r0005'\n)\n"));
  // The folder's quote survives bash's single quotes.
  EXPECT_THAT(script, HasSubstr("exec '/opt/footfall/bin/footfall' sweep task "
                                "'/scratch/it'\\''s here' ${batches[$SLURM_ARRAY_TASK_ID]}\n"));
}

}  // namespace
}  // namespace footfall
