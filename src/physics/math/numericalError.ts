/**
 * The one error a numerical routine raises when it cannot give an answer (an eigen-analysis that
 * does not converge, a singular or non-finite linear system, a matrix that is not positive
 * definite, a fit without a solution). It names the routine and the matrix; the analysis that
 * called it catches it and says in words what it means for the user's input ("the mass matrix is
 * not positive definite: check inertia_matrix in FILE"). The CLI prints it as one line (exit 3).
 */
export type NumericalRoutine = 'eigen-analysis' | 'linear solve' | 'inverse' | 'positive-definiteness check' | 'fit';

export class NumericalError extends Error {
  constructor(
    readonly routine: NumericalRoutine,
    /** What was being computed, in words: 'the 12 x 12 state matrix of the linear model'. */
    readonly subject: string,
    /** Why it failed, in words. */
    readonly reason: string,
  ) {
    super(`the ${routine} of ${subject} failed: ${reason}`);
    this.name = 'NumericalError';
  }
}

/**
 * Runs a library routine (mathjs) and turns whatever it throws, or a non-finite result, into a
 * NumericalError naming the routine and the subject.
 */
export function numerically<T>(routine: NumericalRoutine, subject: string, f: () => T): T {
  try {
    return f();
  } catch (e) {
    if (e instanceof NumericalError) throw e;
    throw new NumericalError(routine, subject, e instanceof Error ? e.message.split('\n')[0].slice(0, 200) : String(e).slice(0, 200));
  }
}
