declare module 'numeric' {
  interface DopriSolution { at(x: number): number[]; x: number[]; msg: string }
  const numeric: {
    dopri(x0: number, x1: number, y0: number[], f: (t: number, y: number[]) => number[], tol?: number, maxit?: number): DopriSolution;
  };
  export default numeric;
}
