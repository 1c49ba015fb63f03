/** A steady environmental load (wind or current) given in NED, applied at the body origin. */
import { ETA, type ForceModel, type ModelWarning } from './forceModel.ts';
import { sincosAt } from '../math/detmath.ts';

export class SteadyLoad implements ForceModel {
  readonly id = 'steady';
  readonly channels: readonly string[] = [];
  readonly warnings: ModelWarning[] = [];
  private readonly trig = new Float64Array(6);

  /** forceNorth, forceEast (N) and yawMoment (N m, about the NED down axis). */
  constructor(public forceNorth: number, public forceEast: number, public yawMoment: number) {}

  addLoads(tau: Float64Array, _time: Float64Array, x: Float64Array): void {
    const fx = this.forceNorth, fy = this.forceEast, n = this.yawMoment;
    // No load (the default, kept so that a live change can add one): nothing to add, and no
    // trigonometry (adding the +-0 products would at most turn a -0 into +0).
    if (fx === 0 && fy === 0 && n === 0) return;
    const sc = this.trig;
    sincosAt(x, ETA + 3, sc, 0); sincosAt(x, ETA + 4, sc, 2); sincosAt(x, ETA + 5, sc, 4);
    const sphi = sc[0], cphi = sc[1], sth = sc[2], cth = sc[3], spsi = sc[4], cpsi = sc[5];
    // f_body = R^T f_ned; the NED moment [0, 0, N] maps to R^T [0, 0, N] (third row of R is R^T's third column).
    tau[0] += cpsi * cth * fx + spsi * cth * fy;
    tau[1] += (-spsi * cphi + cpsi * sth * sphi) * fx + (cpsi * cphi + sphi * sth * spsi) * fy;
    tau[2] += (spsi * sphi + cpsi * cphi * sth) * fx + (-cpsi * sphi + sth * spsi * cphi) * fy;
    tau[3] += -sth * n;
    tau[4] += cth * sphi * n;
    tau[5] += cth * cphi * n;
  }

  sampleChannels(): void { /* no channels */ }

  sampleChannelsAt(): void { /* no channels */ }
}
