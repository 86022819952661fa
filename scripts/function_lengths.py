#!/usr/bin/env python3
"""Prints the C++ function definitions longer than LIMIT lines (signature to closing brace).

Usage: scripts/function_lengths.py LIMIT FILE...   e.g. scripts/function_lengths.py 60 planner/src/*.cpp

A heuristic, not a parser: comments and literals are blanked, then a '{' after ')' (with
const/noexcept/override/trailing return) or after a constructor's initializer list opens a
function; control statements, lambdas and anything nested in a function count as its lines.
Lines: "LENGTH  FILE:LINE  NAME"."""
import re, sys

def strip(src):
    # remove comments, strings, char literals (keep newlines)
    out=[];i=0;n=len(src)
    while i<n:
        c=src[i]
        if src.startswith('//',i):
            j=src.find('\n',i); j=n if j<0 else j; out.append(' '*(j-i)); i=j
        elif src.startswith('/*',i):
            j=src.find('*/',i)+2; out.append(re.sub(r'[^\n]',' ',src[i:j])); i=j
        elif c=='"' or c=="'":
            j=i+1
            while j<n and src[j]!=c:
                j+= 2 if src[j]=='\\' else 1
            out.append(c+' '*(j-i-1)+c); i=j+1
        else: out.append(c); i+=1
    return ''.join(out)

def funcs(path):
    s=strip(open(path).read())
    res=[]; depth=0; stack=[]
    i=0
    for i,c in enumerate(s):
        if c=='{':
            # look back for signature
            pre=s[:i].rstrip()
            head=s[max(0,i-400):i]
            is_fn=False
            m=re.search(r'\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+\s*)?$',pre)
            if m:
                is_fn=True
            # constructor with init list: ") : a(b), c{d} {"
            if not is_fn and re.search(r'\)\s*:\s*[\w\s(),{}.:<>\-+*&]*$', head) and re.search(r'[)}]\s*$',pre):
                is_fn=True
            if is_fn:
                # lambda / control statements excluded
                ctl=re.search(r'\b(if|for|while|switch|catch)\s*\([^;{}]*\)\s*$',pre)
                lam=re.search(r'\]\s*\([^;{}]*\)\s*(mutable)?\s*(->\s*[\w:<>]+\s*)?$',pre)
                if ctl or lam or any(st[1] for st in stack):
                    is_fn=False
            stack.append((i,is_fn))
        elif c=='}':
            if not stack: continue
            start,is_fn=stack.pop()
            if is_fn:
                # signature start line: go back to previous ';' '}' '{' at depth
                pre=s[:start]
                k=max(pre.rfind(';'),pre.rfind('}'),pre.rfind('{'))
                sig=s[k+1:start]
                # skip leading blank lines
                off=k+1+ (len(sig)-len(sig.lstrip()))
                l0=s.count('\n',0,off)+1; l1=s.count('\n',0,i)+1
                name=re.sub(r'\s+',' ',s[off:start]).strip()
                name=re.split(r'\(',name)[0].split()[-1] if '(' in name else name
                res.append((l1-l0+1,l0,name))
    return res

thr=int(sys.argv[1])
for p in sys.argv[2:]:
    for L,l0,name in funcs(p):
        if L>thr: print(f"{L:5d}  {p}:{l0}  {name}")
