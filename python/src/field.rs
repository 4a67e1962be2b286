//! A law's field or part on numpy arrays: [`circumnav::field::bulk`]'s
//! evaluator on rayon's threads, with the GIL released.

use circumnav::choice::Choice as _;
use circumnav::field::bulk::BulkSpec;
use circumnav::field::path::PathFloat;
use circumnav::field::{LawKind, Part};
use circumnav::sim::TargetTrack;
use numpy::ndarray::IxDyn;
use numpy::{Element, PyArrayDyn, PyArrayMethods as _, PyUntypedArrayMethods as _};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::scenario::resolve;
use crate::value_error;

/// Both components of the field at each point, as arrays of `x`'s shape.
type Pair<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>);

/// Evaluates in `T` (f32 or f64); `x` and `y` of the same shape; into
/// `out` when given (two writeable C-contiguous arrays of that shape and
/// dtype), else into new arrays.
fn eval<'py, T: PathFloat + Element + Default + Send + Sync>(
    py: Python<'py>,
    spec: &BulkSpec<'_>,
    x: &Bound<'py, PyArrayDyn<T>>,
    y: &Bound<'py, PyArrayDyn<T>>,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Pair<'py>> {
    let shape = x.shape().to_vec();
    if y.shape() != shape.as_slice() {
        return Err(value_error(format!(
            "x has shape {:?} and y {:?}: they must match (circumnav.field broadcasts them)",
            shape,
            y.shape()
        )));
    }
    let (x, y) = (x.readonly(), y.readonly());
    // A view that is not contiguous is copied once; a contiguous one is read
    // in place.
    let owned = |a: &numpy::PyReadonlyArrayDyn<'py, T>| a.as_array().iter().copied().collect();
    let xs: std::borrow::Cow<'_, [T]> = match x.as_slice() {
        Ok(s) => s.into(),
        Err(_) => std::borrow::Cow::Owned(owned(&x)),
    };
    let ys: std::borrow::Cow<'_, [T]> = match y.as_slice() {
        Ok(s) => s.into(),
        Err(_) => std::borrow::Cow::Owned(owned(&y)),
    };
    // Without `out`, numpy's own new arrays (its allocator asks the kernel
    // for huge pages for large ones, so the first touch costs little).
    let (u, v) = match out {
        Some(out) => out
            .extract()
            .map_err(|_| PyTypeError::new_err("out: expected a pair of arrays (u, v)"))?,
        None => (
            PyArrayDyn::<T>::zeros(py, IxDyn(&shape), false).into_any(),
            PyArrayDyn::<T>::zeros(py, IxDyn(&shape), false).into_any(),
        ),
    };
    let wrong = || {
        PyTypeError::new_err(format!(
            "out: expected two {} arrays of shape {shape:?}, C-contiguous and writeable",
            std::any::type_name::<T>()
        ))
    };
    let (ua, va) = (
        u.cast::<PyArrayDyn<T>>().map_err(|_| wrong())?,
        v.cast::<PyArrayDyn<T>>().map_err(|_| wrong())?,
    );
    if ua.shape() != shape.as_slice() || va.shape() != shape.as_slice() || ua.is(va) {
        return Err(wrong());
    }
    {
        let (mut uw, mut vw) = (
            ua.try_readwrite().map_err(|_| wrong())?,
            va.try_readwrite().map_err(|_| wrong())?,
        );
        let (ox, oy) = (
            uw.as_slice_mut().map_err(|_| wrong())?,
            vw.as_slice_mut().map_err(|_| wrong())?,
        );
        py.detach(|| spec.eval_par(&xs, &ys, ox, oy))
            .map_err(value_error)?;
    }
    Ok((u, v))
}

/// The field of `law` (its `part`) at the points `(x, y)` at time `t`:
/// arrays of one shape and one dtype (float32 or float64), the result in
/// both (or `out`). `circumnav.field` is the documented entry (it
/// broadcasts).
#[pyfunction]
#[pyo3(signature = (scenario, law, part, x, y, t = 0.0, out = None))]
#[allow(clippy::too_many_arguments)]
fn _field<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    law: &str,
    part: &str,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    t: f64,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Pair<'py>> {
    let s = resolve(scenario)?;
    let law = LawKind::parse_named("law", law).map_err(value_error)?;
    let part = Part::parse_named("part", part).map_err(value_error)?;
    if !t.is_finite() {
        return Err(value_error(format!("t = {t}: must be finite")));
    }
    let shape = s.inner.path.kind();
    if !law.flies(shape) {
        return Err(value_error(format!(
            "law `{}` does not fly a `{}` path",
            law.name(),
            shape.name()
        )));
    }
    let config = s.field_config();
    let spec = BulkSpec {
        config,
        target: TargetTrack::new(&s.inner.target).state_at(t),
        law: law.law(),
        part,
    };
    if let (Ok(x), Ok(y)) = (x.cast::<PyArrayDyn<f64>>(), y.cast::<PyArrayDyn<f64>>()) {
        return eval(py, &spec, x, y, out);
    }
    if let (Ok(x), Ok(y)) = (x.cast::<PyArrayDyn<f32>>(), y.cast::<PyArrayDyn<f32>>()) {
        return eval(py, &spec, x, y, out);
    }
    let dtype = |a: &Bound<'py, PyAny>| {
        a.getattr("dtype")
            .and_then(|d| d.str())
            .map_or_else(|_| a.get_type().to_string(), |d| d.to_string())
    };
    Err(PyTypeError::new_err(format!(
        "x ({}) and y ({}): expected numpy arrays of one dtype, float32 or float64",
        dtype(x),
        dtype(y)
    )))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_field, m)?)?;
    Ok(())
}
