//! A crate that depends on `generated` by path.

use generated::{order6, unicycle};

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().expect("numbers")).collect();
    let [gamma, beta, x @ ..] = &args[..] else { panic!("usage: GAMMA BETA X1..X6") };
    let x: [f64; order6::ORDER] = x.try_into().expect("6 state coordinates");
    let p = order6::Params { gamma: *gamma, beta: *beta };
    let u = order6::control(&x, &p);
    println!("control {:?} {:?}", u[0], u[1]);
    let single = order6::single::Params { gamma: *gamma as f32, beta: *beta as f32 };
    let v = order6::single::control(&x.map(|e| e as f32), &single);
    println!("control_f32 {:?} {:?}", v[0], v[1]);
    println!("lyapunov {:?}", order6::lyapunov(&x, &p));
    println!("orders {:?}", generated::ORDERS);
    // The unicycle in its own coordinates, parked from (x, y, θ) = (x1, x2, x3).
    let theta = x[2];
    let pose = unicycle::Pose { x: x[0], y: x[1], theta, cos_theta: theta.cos(), sin_theta: theta.sin() };
    match unicycle::control(&pose, &unicycle::Params { gamma: *gamma, beta: *beta }) {
        Ok([v, omega]) => println!("unicycle {v:?} {omega:?}"),
        Err(refusal) => println!("unicycle refused {refusal:?}"),
    }
}
