/**
 * The analysis API shared by the CLI, scripts/validate.ts and the browser worker: free decay,
 * RAOs (time domain and the frequency domain of the same linear model), BEM-derived RAOs, the
 * mooring static curve, linear modes and the static equilibrium. Everything here is pure and
 * synchronous; progress comes through callbacks.
 */
export { analyseDecay, runDecayAnalysis, DOF_COLUMNS, type DecayResult, type DecayAnalysis, type DecayAnalysisOptions, type DecayAnalysisResult } from './decay.ts';
export {
  naturalPeriods, linearSystem, dampedModes, modeOf, frequencyResponse, DOF_NAMES,
  type NaturalPeriods, type LinearSystem, type DampedMode, type DofName, type ComplexVector,
} from './linearModes.ts';
export {
  fitSinusoid, frequencyDomainRao, raoScenario, runRaoCase, raoSweep, amplitudePhase, phaseDifferenceDeg, raoAgreement,
  raoCsvHeader, raoCsvRow, parseOmegaList, RAO_UNITS,
  type SinusoidFit, type RaoOptions, type RaoCaseResult, type RaoCaseOutcome, type RaoProgress,
} from './rao.ts';
export { bemRaos, bemExcitationNed, bemMatrixNed, BEM_FRAME_SIGN, type BemData, type BodyMatrices } from './bem.ts';
export { mooringStaticCurve, mooringCurveForScenario, type MooringCurve, type MooringCurveResult, type OffsetDof } from './mooringCurve.ts';
export { solveStaticEquilibrium, staticResidual, type EquilibriumResult } from './statics.ts';
