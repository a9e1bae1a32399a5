// The vector and dense-matrix operations CVODE spends its steps in, compiled with the project.
//
// Debian 12's SUNDIALS 6.4.1 is built without optimisation (`objdump -d` of
// libsundials_cvode.so shows every variable of every loop kept on the stack), and on the paper
// run 45 % of the instructions were its serial vector and dense matrix operations on a state of
// eight numbers (docs/performance.md). SUNDIALS makes an operation a pointer in the object's
// table of operations, which clones copy, so the hot ones are replaced here by functions of our
// own that compute the same numbers, bit for bit, in the same order: the same products, sums
// and special cases (a·(x + y) where a linear sum's coefficients are equal), the sums of the
// norms from the first element to the last, compiled without contracting a·x + y into a fused
// multiply-add. `SundialsKernels.*` checks each against the library's own function.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

namespace smarm {

/// Replaces the serial vector's linear sums, scalings, element-wise operations, norms and
/// linear combinations, for it and for every vector later cloned from it.
void use_compiled_kernels(N_Vector serial);

/// Replaces the dense matrix's copy, I + c·A and clone (so the copy CVODE keeps of the
/// Jacobian has them too).
void use_compiled_kernels(SUNMatrix dense);

}  // namespace smarm
