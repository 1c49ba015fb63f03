/**
 * The load that the connections of a system (hawsers, fenders, dynamic lines: connections/) put
 * on one body, handed to its equations of motion as one more force model. The system writes it
 * at every evaluation before the body's derivative (system/bodySystem.ts); it has no channels of
 * its own (the connections report their forces).
 */
import type { ForceModel, ModelWarning } from './forceModel.ts';

export class AppliedLoad implements ForceModel {
  readonly id = 'connections';
  readonly channels: readonly string[] = [];
  readonly warnings: ModelWarning[] = [];
  /** [X, Y, Z, K, M, N], body frame, moments about the body origin. */
  readonly load = new Float64Array(6);

  addLoads(tau: Float64Array): void {
    const l = this.load;
    tau[0] += l[0]; tau[1] += l[1]; tau[2] += l[2]; tau[3] += l[3]; tau[4] += l[4]; tau[5] += l[5];
  }

  sampleChannels(): void {}
}
