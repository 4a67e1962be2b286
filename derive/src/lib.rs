//! `#[derive(Fields)]` for circumnav's scenario sections.
//!
//! A section is a plain struct read and written by serde's derives; this
//! derive adds what the rest of circumnav needs to walk it (sweep paths,
//! sliders, the README's table, range checks): for each field its key (serde's
//! `rename`, else the field's name), its doc comment, whether it has a default
//! (serde's `default`, on the field or the struct) and its declaration, the
//! builder calls in `#[field(...)]` applied to `Meta::new()`:
//!
//! ```text
//! /// Airspeed v.
//! #[field(unit("length/s"), rule(Positive), slider("vehicle speed v", 0.1, 20.0, true))]
//! pub speed: f64,
//! ```
//!
//! A struct-level `#[fields(rules = path)]` names a function
//! `fn(&Self, &At) -> Result<(), Invalid>` for the rules that tie several
//! fields together.

use proc_macro::TokenStream;
use quote::quote;
use syn::{Data, DeriveInput, Expr, Fields, LitStr, parse_macro_input, punctuated::Punctuated};

/// Implements `crate::decl::Fields` and `crate::decl::Node` for a section.
#[proc_macro_derive(Fields, attributes(field, fields))]
pub fn derive_fields(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    expand(&input)
        .unwrap_or_else(|e| e.to_compile_error())
        .into()
}

/// What serde's attributes say about a field (or the struct).
#[derive(Default)]
struct Serde {
    rename: Option<String>,
    /// `default` (`Some(None)`) or `default = "path"` (`Some(Some(path))`).
    default: Option<Option<syn::Path>>,
    with: Option<String>,
}

fn serde_of(attrs: &[syn::Attribute]) -> syn::Result<Serde> {
    let mut out = Serde::default();
    for a in attrs.iter().filter(|a| a.path().is_ident("serde")) {
        a.parse_nested_meta(|m| {
            let name = m
                .path
                .get_ident()
                .map(ToString::to_string)
                .unwrap_or_default();
            if m.input.peek(syn::Token![=]) {
                let v: LitStr = m.value()?.parse()?;
                match name.as_str() {
                    "rename" => out.rename = Some(v.value()),
                    "default" => out.default = Some(Some(v.parse()?)),
                    "with" => out.with = Some(v.value()),
                    _ => {}
                }
            } else if name == "default" {
                out.default = Some(None);
            } else if m.input.peek(syn::token::Paren) {
                m.parse_nested_meta(|inner| {
                    if inner.input.peek(syn::Token![=]) {
                        let _: Expr = inner.value()?.parse()?;
                    }
                    Ok(())
                })?;
            }
            Ok(())
        })?;
    }
    Ok(out)
}

/// The doc comment's lines joined, without the final full stop.
fn doc_of(attrs: &[syn::Attribute]) -> String {
    doc_text(attrs).trim_end_matches('.').to_owned()
}

/// The doc comment's lines joined.
fn doc_text(attrs: &[syn::Attribute]) -> String {
    let lines: Vec<String> = attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value()),
                _ => None,
            },
            _ => None,
        })
        .map(|l| l.trim().to_owned())
        .collect();
    lines.join(" ").trim().to_owned()
}

fn expand(input: &DeriveInput) -> syn::Result<proc_macro2::TokenStream> {
    let name = &input.ident;
    let Data::Struct(data) = &input.data else {
        return Err(syn::Error::new_spanned(
            name,
            "Fields is derived for structs",
        ));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(syn::Error::new_spanned(name, "Fields needs named fields"));
    };
    let struct_default = serde_of(&input.attrs)?.default.is_some();
    let mut rules = None;
    for a in input.attrs.iter().filter(|a| a.path().is_ident("fields")) {
        a.parse_nested_meta(|m| {
            if m.path.is_ident("rules") {
                rules = Some(m.value()?.parse::<syn::Path>()?);
                Ok(())
            } else {
                Err(m.error("expected `rules = path`"))
            }
        })?;
    }
    let mut visits = Vec::new();
    let mut views = Vec::new();
    for f in &fields.named {
        let ident = f.ident.as_ref().expect("named");
        let ty = &f.ty;
        let serde = serde_of(&f.attrs)?;
        let key = serde.rename.clone().unwrap_or_else(|| ident.to_string());
        let doc = doc_of(&f.attrs);
        let mut calls = Vec::new();
        for a in f.attrs.iter().filter(|a| a.path().is_ident("field")) {
            calls.extend(a.parse_args_with(Punctuated::<Expr, syn::Token![,]>::parse_terminated)?);
        }
        let degrees = calls.iter().any(|c| {
            matches!(c, Expr::Path(p) if p.path.is_ident("degrees") || p.path.is_ident("degrees_per_s"))
        });
        let with_degrees = serde
            .with
            .as_deref()
            .is_some_and(|w| w.ends_with("degrees"));
        if degrees != with_degrees {
            return Err(syn::Error::new_spanned(
                ident,
                "a field in degrees needs both `#[field(degrees)]` (or `degrees_per_s`) and `#[serde(with = \"crate::decl::degrees\")]`",
            ));
        }
        let builder = calls.iter().map(|c| match c {
            Expr::Path(p) => quote!(.#p()),
            Expr::Call(call) => {
                let func = &call.func;
                let args = &call.args;
                quote!(.#func(#args))
            }
            other => {
                syn::Error::new_spanned(other, "expected `name` or `name(args)`").to_compile_error()
            }
        });
        let default = match (&serde.default, struct_default) {
            (Some(Some(path)), _) => quote!(Some(|d| crate::decl::Node::show(&#path(), d))),
            (Some(None), _) => {
                quote!(Some(|d| crate::decl::Node::show(&<#ty as Default>::default(), d)))
            }
            (None, true) => {
                quote!(Some(|d| crate::decl::Node::show(&<#name as Default>::default().#ident, d)))
            }
            (None, false) => quote!(None),
        };
        let decl = quote! {
            &crate::decl::Decl {
                key: #key,
                default: #default,
                meta: {
                    #[allow(unused_imports)]
                    use crate::decl::Rule::*;
                    crate::decl::Meta::new().with_doc(#doc) #(#builder)*
                },
            }
        };
        visits.push(quote!(f(#decl, &mut self.#ident);));
        views.push(quote!(f(#decl, &self.#ident);));
    }
    let rules = rules.map(|path| {
        quote! {
            fn rules(&self, at: &crate::decl::At) -> Result<(), crate::decl::Invalid> {
                #path(self, at)
            }
        }
    });
    Ok(quote! {
        impl crate::decl::Fields for #name {
            fn fields(&mut self, f: &mut dyn FnMut(&crate::decl::Decl, &mut dyn crate::decl::Node)) {
                #(#visits)*
            }
            fn fields_ref(&self, f: &mut dyn FnMut(&crate::decl::Decl, &dyn crate::decl::Node)) {
                #(#views)*
            }
            #rules
        }

        impl crate::decl::Node for #name {
            fn slot(&mut self) -> crate::decl::Slot<'_> {
                crate::decl::Slot::Table(self)
            }
            fn check(&self, _: &crate::decl::Decl, at: &str) -> Result<(), crate::decl::Invalid> {
                crate::decl::check(self, &crate::decl::At(at.to_owned()))
            }
            fn kind(&self) -> String {
                "table".to_owned()
            }
        }
    })
}

/// Implements `crate::decl::Metrics` for a report: each field with a
/// `#[metric(...)]` (an `Option<f64>`; `None` is null) is a metric, its key
/// the field's name, its doc line the doc comment, and the builder calls
/// in the attribute (`label("…")`, `unit("…")`, `precision(n)`,
/// `null_when("…")`, `sweeps`, `higher_is_better`) applied to
/// `Metric::new`. Other fields pass through (the JSON comes from serde).
#[proc_macro_derive(Metrics, attributes(metric))]
pub fn derive_metrics(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    expand_metrics(&input)
        .unwrap_or_else(|e| e.to_compile_error())
        .into()
}

fn expand_metrics(input: &DeriveInput) -> syn::Result<proc_macro2::TokenStream> {
    let name = &input.ident;
    let Data::Struct(syn::DataStruct {
        fields: Fields::Named(fields),
        ..
    }) = &input.data
    else {
        return Err(syn::Error::new_spanned(
            name,
            "Metrics needs a struct with named fields",
        ));
    };
    let mut metrics = Vec::new();
    for f in &fields.named {
        let Some(attr) = f.attrs.iter().find(|a| a.path().is_ident("metric")) else {
            continue;
        };
        let ident = f.ident.as_ref().expect("named");
        let key = ident.to_string();
        let doc = doc_text(&f.attrs);
        let calls = attr.parse_args_with(Punctuated::<Expr, syn::Token![,]>::parse_terminated)?;
        let builder = calls.iter().map(builder_call);
        metrics.push(quote! {
            crate::decl::Metric::new(#key, #doc, |m: &#name| m.#ident) #(#builder)*
        });
    }
    Ok(quote! {
        impl crate::decl::Metrics for #name {
            const METRICS: &'static [crate::decl::Metric<Self>] = &[#(#metrics),*];
        }
    })
}

/// `name` as `.name()`, `name(args)` as `.name(args)`.
fn builder_call(c: &Expr) -> proc_macro2::TokenStream {
    match c {
        Expr::Path(p) => quote!(.#p()),
        Expr::Call(call) => {
            let func = &call.func;
            let args = &call.args;
            quote!(.#func(#args))
        }
        other => {
            syn::Error::new_spanned(other, "expected `name` or `name(args)`").to_compile_error()
        }
    }
}
